#include "sim/lighthouse/constellation.h"
#include "core/units.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/io/yaml_map.h"

namespace camstick::sim::lighthouse {
namespace {
constexpr double kDeg = units::kRadPerDeg;
}

Constellation vive_controller_constellation() {
  Constellation c;
  constexpr double kRingRadius = 0.05, kFaceRadius = 0.035, kRingHalfHeight = 0.01;
  for (int k = 0; k < 16; ++k) {
    const double azimuth = 2.0 * M_PI * k / 16.0;
    const double tilt = (k % 2 == 0 ? 15.0 : 45.0) * kDeg;
    const Eigen::Vector3d radial(std::cos(azimuth), std::sin(azimuth), 0.0);
    const double z = (k % 2 == 0 ? -kRingHalfHeight : kRingHalfHeight);
    c.diodes.push_back({kRingRadius * radial + Eigen::Vector3d(0, 0, z),
                        (std::cos(tilt) * radial + std::sin(tilt) * Eigen::Vector3d::UnitZ()).normalized()});
  }
  for (int k = 0; k < 8; ++k) {
    const double azimuth = 2.0 * M_PI * (k + 0.5) / 8.0;
    const Eigen::Vector3d radial(std::cos(azimuth), std::sin(azimuth), 0.0);
    const double tilt = 70.0 * kDeg;
    c.diodes.push_back({kFaceRadius * radial + Eigen::Vector3d(0, 0, kRingHalfHeight),
                        (std::cos(tilt) * radial + std::sin(tilt) * Eigen::Vector3d::UnitZ()).normalized()});
  }
  return c;
}

Constellation parse_constellation(const YAML::Node& node, const std::string& file, const std::string& prefix,
                                  const std::string& owner) {
  io::YamlMap m(node, file, prefix);
  Constellation c;
  if (m.has("preset")) {
    m.choice("preset", {"vive_controller"});
    c = vive_controller_constellation();
  } else {
    const YAML::Node list = m.raw("diodes");
    if (!list.IsSequence()) m.fail("diodes", "not a list", "[[px, py, pz, nx, ny, nz], ...]");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node& d = list[i];
      if (!d.IsSequence() || d.size() != 6) {
        m.fail("diodes", fmt::format("entry {} is not 6 numbers", i), "[px, py, pz, nx, ny, nz] (m, unit normal)");
      }
      Eigen::Matrix<double, 6, 1> v;
      for (int k = 0; k < 6; ++k) {
        try {
          v[k] = d[k].as<double>();
        } catch (const YAML::Exception&) {
          m.fail("diodes", fmt::format("entry {} has a value that is not a number", i), "numbers");
        }
      }
      if (!v.allFinite() || v.tail<3>().norm() < 1e-9) {
        m.fail("diodes", fmt::format("entry {} has no finite non-zero normal", i), "a finite non-zero normal");
      }
      c.diodes.push_back({v.head<3>(), v.tail<3>().normalized()});
    }
  }
  m.finish();
  if (c.diodes.size() < 4) {
    throw InputError(fmt::format("{}: the constellation of {} ('{}') has {} diode(s) (expected at least 4)", file,
                                 owner, prefix, c.diodes.size()));
  }
  return c;
}

}  // namespace camstick::sim::lighthouse
