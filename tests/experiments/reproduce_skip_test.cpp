// reproduce --skip: every registered experiment but the skipped ones, and one-line errors
// for an id that is not registered or a list that skips them all.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "experiments/reproduce.h"

namespace camstick::experiments {
namespace {

TEST(ReproduceSkip, KeepsEveryRegisteredExperimentButTheSkippedOnes) {
  const std::set<std::string> rest = all_but({"E2R", "V1"});
  std::set<std::string> expected;
  for (const auto& [id, entry] : registered_experiments()) {
    if (id != "E2R" && id != "V1") expected.insert(id);
  }
  ASSERT_EQ(expected.size() + 2, registered_experiments().size()) << "E2R and V1 must be registered";
  EXPECT_EQ(rest, expected);
}

TEST(ReproduceSkip, UnknownIdOrNothingLeftIsBadInput) {
  try {
    all_but({"E2R", "E99"});
    FAIL() << "E99 accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith("--skip: unknown experiment 'E99' (expected one of: E1, "));
  }
  std::vector<std::string> every;
  for (const auto& [id, entry] : registered_experiments()) every.push_back(id);
  EXPECT_THROW(all_but(every), InputError);
}

}  // namespace
}  // namespace camstick::experiments
