#pragma once
// The text of an expected error, for the unit tests that check what a message names
// (docs/reliability.md: every error names the file, key or path and what is allowed).
#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace error_message {

/// The what() of the `Error` that `action` throws, or nothing if it throws none.
template <class Error, class Action>
std::optional<std::string> thrown(Action&& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return std::nullopt;
}

/// The message, or "" if `action` throws none: a test that then looks for a phrase in it
/// fails, and one that wants "" reads it as "no error".
template <class Error, class Action>
std::string of(Action&& action) {
  return thrown<Error>(action).value_or("");
}

/// As `of`, and a test failure where `action` throws nothing: for the checks whose phrases
/// could also be absent from a message that is not there.
template <class Error, class Action>
std::string required(Action&& action) {
  const std::optional<std::string> message = thrown<Error>(action);
  if (!message) ADD_FAILURE() << "expected an error, and nothing was thrown";
  return message.value_or("");
}

}  // namespace error_message
