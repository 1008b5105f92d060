#pragma once
// The text of an expected error, for the unit tests that check what a message names
// (docs/reliability.md: every error names the file, key or path and what is allowed).
#include <gtest/gtest.h>

#include <string>

namespace error_message {

/// The what() of the `Error` that `action` throws, or "" if it throws none: a test that then
/// looks for a phrase in it fails, and one that wants "" reads it as "no error".
template <class Error, class Action>
std::string of(Action&& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

/// As `of`, and a test failure where `action` throws nothing: for the checks whose phrases
/// could also be absent from a message that is not there.
template <class Error, class Action>
std::string required(Action&& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error, and nothing was thrown";
  return {};
}

}  // namespace error_message
