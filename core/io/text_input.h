#pragma once
/// The conventions every text reader of camstick accepts, so that files written by other
/// tools load: a UTF-8 byte-order mark at the start, CRLF or LF line ends, surrounding
/// spaces, and numbers with a leading '+' ("+1.5") — std::from_chars alone takes none of
/// these.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace camstick::io {

/// One line of a text file: its 1-based number and its text without the line end.
struct TextLine {
  int number = 0;
  std::string text;
};

/// The lines of `text`, a leading UTF-8 BOM removed and a trailing '\r' stripped from each.
std::vector<TextLine> split_lines(std::string_view text);
/// `text` without a leading UTF-8 BOM.
std::string_view strip_bom(std::string_view text);
/// `text` without leading and trailing spaces and tabs.
std::string trim(std::string_view text);
/// The whole of `text` as a double (decimal or exponent form, optional sign), else nullopt.
/// "inf" and "nan" parse; callers that need finite values check.
std::optional<double> parse_number(std::string_view text);
/// The whole of `text` as a signed 64-bit integer (optional sign), else nullopt.
std::optional<std::int64_t> parse_integer(std::string_view text);
/// The `count` comma-separated finite numbers of `line` into values[0..count), each cell
/// trimmed; InputError "<source>:<line_number>: '<line>' (expected <count> comma-separated
/// numbers)" for another count and "<source>:<line_number>: field K '<cell>' (expected a
/// finite number)" for a cell that is not one.
void parse_finite_fields(const std::string& line, double* values, int count, const std::string& source_name,
                         int line_number);
/// Nanoseconds to seconds, the integer seconds and the fraction converted separately so
/// that the result is the double nearest ns / 1e9 for stamps within double's range.
double seconds_from_ns(std::int64_t ns);
/// Seconds to the nearest integer nanosecond.
std::int64_t ns_from_seconds(double t_s);

}  // namespace camstick::io
