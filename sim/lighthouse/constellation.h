#pragma once
/// A controller's photodiode constellation: positions p_H (m) and outward unit normals
/// n_H of its diodes in the controller frame H. The built-in `vive_controller` layout is
/// a choice, not a copy of HTC's calibration: 24 diodes on the controller's head, a ring
/// of 0.05 m radius (the Vive controller's head is about 0.1 m across) in H's xy plane,
/// 16 on the ring's rim with radial normals tilted alternately 15 and 45 deg upward
/// (+z), and 8 on its upper face at 0.035 m radius with normals 70 deg up; H's z axis
/// points up along the handle. A scenario may list its own diodes instead.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/geometry/types.h"

namespace camstick::sim::lighthouse {

struct Diode {
  Eigen::Vector3d p_H = Eigen::Vector3d::Zero();  ///< position (m)
  Eigen::Vector3d n_H = Eigen::Vector3d::UnitZ(); ///< outward unit normal
};

struct Constellation {
  std::vector<Diode> diodes;
};

/// The built-in layout described above.
Constellation vive_controller_constellation();

/// Reads `{preset: vive_controller}` or `{diodes: [[px, py, pz, nx, ny, nz], ...]}` (m;
/// normals are normalised); `owner` names the controller in messages. Fewer than four
/// diodes is an InputError naming the owner: no pose is determined by fewer.
Constellation parse_constellation(const YAML::Node& node, const std::string& file, const std::string& prefix,
                                  const std::string& owner);

}  // namespace camstick::sim::lighthouse
