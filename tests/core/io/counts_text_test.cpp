#include "core/io/counts_text.h"

#include <gtest/gtest.h>

namespace camstick::io {
namespace {

TEST(CountsText, OneStyleEveryEntryInTheMapsOrder) {
  EXPECT_EQ(counts_text({{"outlier", 3}, {"non_finite", 0}, {"discontinuous", 12}}),
            "discontinuous 12; non_finite 0; outlier 3");
  EXPECT_EQ(counts_text({}), "none");
  EXPECT_EQ(counts_text({}, "nothing"), "nothing");
}

}  // namespace
}  // namespace camstick::io
