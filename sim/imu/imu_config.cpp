#include "sim/imu/imu_config.h"

#include <fmt/format.h>

#include <set>

#include "core/io/yaml_map.h"
#include "sim/random_streams.h"

namespace camstick::sim::imu {

ImuConfig imu_config(const Scenario& scenario) {
  ImuConfig c;
  if (!scenario.imu || scenario.imu.IsNull()) return c;
  io::YamlMap m(scenario.imu, scenario.file, "imu");
  std::set<int> seen;
  for (const double d : m.numbers("devices", -1, 0.0, 2.0)) {
    const int device = static_cast<int>(d);
    if (device != d || !seen.insert(device).second) {
      m.fail("devices", fmt::format("{}", d), "distinct device numbers 0 (camera), 1, 2 (controllers)");
    }
    c.devices.push_back(device);
  }
  c.parameters = read_imu_parameters(m);
  m.finish();
  return c;
}

Pose T_S_I(const Scenario& scenario, int device) {
  return device == 1 ? scenario.stick.T_S_H1 : device == 2 ? scenario.stick.T_S_H2 : scenario.stick.T_S_C;
}

ImuModel make_imu(const ImuParameters& parameters, std::uint64_t dataset_seed, int device) {
  return ImuModel(parameters, make_stream(dataset_seed, "imu", device));
}

}  // namespace camstick::sim::imu
