#pragma once
/// The calibration target of the paper: square ArUco markers on the inside of a 3D
/// corner. Frame B has its origin at the corner vertex and its axes along the three
/// edges; the three faces are B's coordinate planes. A face frame F has its origin at B's
/// origin, its plate spanning [0, plate_size_m]^2 in F's xy-plane and its z-axis the
/// face normal pointing into the corner's open octant:
///   face xy: (x_F, y_F, z_F) = (x_B, y_B, z_B)
///   face yz: (x_F, y_F, z_F) = (y_B, z_B, x_B)
///   face zx: (x_F, y_F, z_F) = (z_B, x_B, y_B)
/// A marker frame M is ArUco's: origin at the marker centre, x to the right and y up in
/// the printed marker, z out of it (towards the camera); its four corners, in the order
/// OpenCV's detector reports them, are (-L/2, L/2), (L/2, L/2), (L/2, -L/2), (-L/2, -L/2)
/// with L = marker_size_m (m). Lengths are in metres.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/types.h"

namespace camstick::vision {

enum class Face { xy, yz, zx };

/// Rotation R_B_F of a face frame (see the file comment).
Eigen::Matrix3d face_rotation(Face face);
/// "xy", "yz" or "zx".
std::string face_name(Face face);

struct MarkerPlacement {
  int id = 0;                 ///< ArUco id within the dictionary
  std::optional<Face> face;   ///< the face it is printed on (absent for measured placements)
  Pose T_B_M = Pose::Identity();  ///< marker frame in the target frame (m)
};

struct TargetModel {
  std::string dictionary = "DICT_4X4_50";  ///< OpenCV predefined dictionary name
  double marker_size_m = 0.10;  ///< edge length of the black square, border included (m)
  double plate_size_m = 0.15;   ///< edge length of each face's square plate (m)
  std::vector<MarkerPlacement> markers;

  /// The marker with `id`, or nullptr.
  const MarkerPlacement* find(int id) const;
  /// The four corners of marker `id` in B (m), in OpenCV's detection order.
  std::array<Eigen::Vector3d, 4> corners_B(const MarkerPlacement& marker) const;
  /// Throws InputError (prefixed by `context`) unless the model is usable: at least one
  /// marker, unique ids, a known dictionary holding every id, positive sizes and each
  /// face-placed marker inside its plate.
  void validate(const std::string& context) const;
};

/// Pose of a marker printed on `face` with its centre at (a, b) in the face's (x_F, y_F)
/// coordinates (m), its axes those of F.
Pose face_marker_pose(Face face, double a_m, double b_m);

/// The four corners of a marker of edge `size_m` in its own frame M (m), detection order.
std::array<Eigen::Vector3d, 4> marker_corners_M(double size_m);

}  // namespace camstick::vision
