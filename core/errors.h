#pragma once
/// Error types shared by every layer. An InputError is the user's to fix (a file, a line,
/// a key or a value that is not what was expected); the CLI exits 2 for it. Any other
/// exception is a failure of the run; the CLI exits 1 for it.
#include <stdexcept>
#include <string>

namespace camstick {

/// Bad input: the message names the file, line, key or value and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A computation could not produce a trustworthy answer from valid input (e.g. a
/// degenerate calibration motion). The message says what is missing.
class DegenerateInputError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace camstick
