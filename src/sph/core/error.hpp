#pragma once
// The three kinds of failure a user can meet, each with its own exit status (docs/reliability.md).
#include <stdexcept>
#include <string>

namespace sph {

/// Bad input: a case or study file, a --set override, a command-line value. Exit status 2.
/// The message names the file, line and column where known, the key, what was given and
/// what is allowed.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A run that went unstable (NaN, density blow-up, particle in a wall). Exit status 3.
struct InstabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Anything else that stops a command on purpose (I/O failure, corrupt checkpoint). Exit status 1.
struct RuntimeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int exit_input_error = 2;
inline constexpr int exit_instability = 3;

}  // namespace sph
