#include "tests/drivers/ros_test_support.h"

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <memory>

#include "drivers/hil/hil.h"
#include "drivers/hil/ros1/ros_client.h"
#include "drivers/live/process.h"
#include "drivers/ros1/ros_master.h"

namespace camstick::testing {
namespace {

std::unique_ptr<drivers::RosMasterProcess>& master() {
  static std::unique_ptr<drivers::RosMasterProcess> m;
  return m;
}

class RosEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    if (ros::isStarted()) ros::shutdown();
    master().reset();
  }
};

}  // namespace

const std::string& shared_master_uri() {
  if (!master()) {
    master() = std::make_unique<drivers::RosMasterProcess>();
    drivers::start_ros_client(master()->uri());
  }
  return master()->uri();
}

std::map<std::string, std::string> shared_master_environment() {
  shared_master_uri();
  return master()->environment();
}

}  // namespace camstick::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new camstick::testing::RosEnvironment);
  return RUN_ALL_TESTS();
}
