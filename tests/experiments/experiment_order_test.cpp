#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace camstick::experiments {
namespace {

TEST(ExperimentIdOrder, IsThePapersReadingOrderNotTheText) {
  const std::vector<std::string> in_order = {"E1", "E2", "E2R", "E3", "E9", "E10", "E11", "U1", "V1"};
  const ExperimentIdOrder before;
  for (size_t i = 0; i < in_order.size(); ++i) {
    for (size_t j = 0; j < in_order.size(); ++j) {
      EXPECT_EQ(before(in_order[i], in_order[j]), i < j) << in_order[i] << " vs " << in_order[j];
    }
  }
}

TEST(ExperimentIdOrder, TheRegistryListsE10AfterE9) {
  std::vector<std::string> ids;
  for (const auto& [id, entry] : registered_experiments()) ids.push_back(id);
  const auto at = [&](const std::string& id) { return std::find(ids.begin(), ids.end(), id) - ids.begin(); };
  ASSERT_LT(at("E10"), static_cast<long>(ids.size()));
  EXPECT_LT(at("E9"), at("E10"));
  EXPECT_LT(at("E10"), at("U1"));
  EXPECT_EQ(ids.front(), "E1");
}

}  // namespace
}  // namespace camstick::experiments
