#pragma once
/// Error types shared by every layer. An InputError is the user's to fix (a file, a line,
/// a key or a value that is not what was expected); the CLI exits 2 for it. Any other
/// exception is a failure of the run; the CLI exits 1 for it.
#include <stdexcept>
#include <string>

namespace camstick {

/// `text` as one printable line: a line break, a NUL or another control byte (which a
/// hostile file or a --set value can put into a message) becomes a visible escape (a
/// backslash and `n`, `r` or `xNN`), so that the message is neither cut short at a NUL nor
/// split into two lines.
inline std::string one_line(const std::string& text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (byte < 0x20 && c != '\t') {
      out += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 15];
    } else if (byte == 0x7f) {
      out += "\\x7f";
    } else {
      out += c;
    }
  }
  return out;
}

/// Bad input: the message names the file, line, key or value and what was expected. It is
/// kept on one printable line (one_line).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(one_line(what)) {}
  explicit InputError(const char* what) : InputError(std::string(what)) {}
};

/// A computation could not produce a trustworthy answer from valid input (e.g. a
/// degenerate calibration motion). The message says what is missing.
class DegenerateInputError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace camstick
