// What the reports name of a file: its path in the source tree, never the machine's.
#include <gtest/gtest.h>

#include <string>

#include "experiments/common.h"

namespace camstick::experiments {
namespace {

TEST(SourceRelativePath, AFileOfTheSourceTreeIsNamedFromItsRootAndAnyOtherAsGiven) {
  const std::string root = CAMSTICK_SOURCE_DIR;
  EXPECT_EQ(source_relative_path(root + "/scenarios/paper_square.yaml"), "scenarios/paper_square.yaml");
  EXPECT_EQ(source_relative_path(root + "/scenarios/../scenarios/paper_square.yaml"), "scenarios/paper_square.yaml");
  // A sibling directory whose name starts with the root's is outside it.
  EXPECT_EQ(source_relative_path(root + "2/scenarios/x.yaml"), root + "2/scenarios/x.yaml");
  EXPECT_EQ(source_relative_path("/tmp/my_scenario.yaml"), "/tmp/my_scenario.yaml");
}

}  // namespace
}  // namespace camstick::experiments
