#include "core/vision/target_model.h"

#include <fmt/format.h>

#include <set>

#include "core/errors.h"
#include "core/vision/aruco_dictionary.h"

namespace camstick::vision {

Eigen::Matrix3d face_rotation(Face face) {
  Eigen::Matrix3d R_B_F;
  switch (face) {
    case Face::xy: R_B_F = Eigen::Matrix3d::Identity(); break;
    case Face::yz: R_B_F << 0, 0, 1, 1, 0, 0, 0, 1, 0; break;  // columns e_y, e_z, e_x
    case Face::zx: R_B_F << 0, 1, 0, 0, 0, 1, 1, 0, 0; break;  // columns e_z, e_x, e_y
  }
  return R_B_F;
}

std::string face_name(Face face) {
  switch (face) {
    case Face::xy: return "xy";
    case Face::yz: return "yz";
    case Face::zx: return "zx";
  }
  return "xy";
}

Pose face_marker_pose(Face face, double a_m, double b_m) {
  Pose T_B_M = Pose::Identity();
  T_B_M.linear() = face_rotation(face);
  T_B_M.translation() = face_rotation(face) * Eigen::Vector3d(a_m, b_m, 0.0);
  return T_B_M;
}

std::array<Eigen::Vector3d, 4> marker_corners_M(double size_m) {
  const double h = 0.5 * size_m;
  return {Eigen::Vector3d(-h, h, 0.0), Eigen::Vector3d(h, h, 0.0), Eigen::Vector3d(h, -h, 0.0),
          Eigen::Vector3d(-h, -h, 0.0)};
}

const MarkerPlacement* TargetModel::find(int id) const {
  for (const MarkerPlacement& m : markers) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

std::array<Eigen::Vector3d, 4> TargetModel::corners_B(const MarkerPlacement& marker) const {
  std::array<Eigen::Vector3d, 4> corners = marker_corners_M(marker_size_m);
  for (Eigen::Vector3d& p : corners) p = marker.T_B_M * p;
  return corners;
}

void TargetModel::validate(const std::string& context) const {
  if (markers.empty()) throw InputError(context + ": target.markers is empty (expected at least one marker)");
  if (!(marker_size_m > 0.0)) {
    throw InputError(fmt::format("{}: target.marker_size_m is {} (expected > 0)", context, marker_size_m));
  }
  if (!(plate_size_m >= marker_size_m)) {
    throw InputError(fmt::format("{}: target.plate_size_m is {} (expected >= marker_size_m {})", context,
                                 plate_size_m, marker_size_m));
  }
  const int size = dictionary_size(dictionary, context + ": target.dictionary");
  std::set<int> ids;
  for (const MarkerPlacement& m : markers) {
    if (m.id < 0 || m.id >= size) {
      throw InputError(fmt::format("{}: target marker id {} is not in {} (expected 0..{})", context, m.id,
                                   dictionary, size - 1));
    }
    if (!ids.insert(m.id).second) {
      throw InputError(fmt::format("{}: target marker id {} appears twice (expected unique ids)", context, m.id));
    }
    if (m.face) {
      // The marker's square must lie on its plate: |centre - half| >= 0 and <= plate.
      const Eigen::Vector3d c_F = face_rotation(*m.face).transpose() * m.T_B_M.translation();
      const double h = 0.5 * marker_size_m;
      if (c_F.x() - h < -1e-12 || c_F.y() - h < -1e-12 || c_F.x() + h > plate_size_m + 1e-12 ||
          c_F.y() + h > plate_size_m + 1e-12) {
        throw InputError(fmt::format("{}: target marker {} at centre ({}, {}) m does not fit on its {} plate "
                                     "(expected the {} m square inside [0, {}]^2)",
                                     context, m.id, c_F.x(), c_F.y(), face_name(*m.face), marker_size_m,
                                     plate_size_m));
      }
    }
  }
}

}  // namespace camstick::vision
