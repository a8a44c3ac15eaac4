// The stamped covariance CSV (core/io/covariance_csv.h): what detect writes reads back, and
// every malformed line is refused with its line number.
#include "core/io/covariance_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"

namespace camstick::io {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    parse_covariance_csv(text, "c.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CovarianceCsv, RoundTripsToItsPrintedDigits) {
  Matrix6d A = Matrix6d::Random();
  const Matrix6d C = A * A.transpose() * 1e-6;
  const StampedCovariances written = {{0.5, C}, {1.25, 2.0 * C}};
  const StampedCovariances read = parse_covariance_csv(format_covariance_csv(written), "c.csv");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_DOUBLE_EQ(read[1].first, 1.25);
  EXPECT_LT((read[1].second - 2.0 * C).cwiseAbs().maxCoeff(), 1e-9 * C.cwiseAbs().maxCoeff() * 2.0);
  // Other tools' conventions: a BOM and CRLF.
  std::string crlf = "\xEF\xBB\xBF" + format_covariance_csv(written);
  for (size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2)) crlf.insert(at, "\r");
  EXPECT_EQ(parse_covariance_csv(crlf, "c.csv").size(), 2u);
}

TEST(CovarianceCsv, RefusesMalformedLinesWithTheirNumber) {
  const std::string good = format_covariance_csv({{0.5, Matrix6d::Identity()}});
  const std::string header = good.substr(0, good.find('\n') + 1);
  const std::string row = good.substr(good.find('\n') + 1);
  EXPECT_THAT(error_of("t,c00\n"), HasSubstr("c.csv:1: header 't,c00'"));
  EXPECT_THAT(error_of(header + "0.5,1,2\n"), HasSubstr("c.csv:2: '0.5,1,2' (expected 37 comma-separated numbers)"));
  std::string nan_row = row;
  nan_row.replace(nan_row.find(',') + 1, 15, "nan            ");
  EXPECT_THAT(error_of(header + nan_row), HasSubstr("c.csv:2: field 2"));
  EXPECT_THAT(error_of(header + row + row), HasSubstr("c.csv:3: t_s 0.500000000 after 0.500000000"));
  Matrix6d asymmetric = Matrix6d::Identity();
  asymmetric(0, 1) = 0.5;
  const std::string bad = format_covariance_csv({{0.5, asymmetric}});
  EXPECT_THAT(error_of(bad), HasSubstr("c.csv:2: the covariance is not symmetric"));
  Matrix6d negative = Matrix6d::Identity();
  negative(0, 1) = negative(1, 0) = 2.0;
  EXPECT_THAT(error_of(format_covariance_csv({{0.5, negative}})), HasSubstr("not positive semi-definite"));
  EXPECT_THAT(error_of(""), HasSubstr("c.csv:1: no header"));
}

}  // namespace
}  // namespace camstick::io
