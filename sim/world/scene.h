#pragma once
/// The tracker's scene as Bullet bodies: the tank (floor, four walls, the rim on top of
/// them), the stick (pole, cross-bar, the two controllers' heads, the camera housing),
/// the three-plate target at T_W_B, the operator (capsules for torso, head and arms;
/// they walk with the stick and hold its pole) and the base stations' housings.
/// set_stick_pose() moves everything that moves with the stick; clear_line() says
/// whether light travels between two points (metres, world frame W).
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "sim/world/collision_world.h"
#include "sim/world/world_config.h"

namespace camstick::sim::world {

/// Controller and camera poses on the stick (as the scenario's `stick:` states them).
struct StickFrames {
  Pose T_S_H1 = Pose::Identity(), T_S_H2 = Pose::Identity(), T_S_C = Pose::Identity();
};

class Scene {
 public:
  Scene(const WorldConfig& config, const StickFrames& stick, const Pose& T_W_B);

  /// Moves the stick, its controllers and housing, and the operator to the stick pose
  /// T_W_S at time t_s (s; the covers of the config are over their controller then).
  void set_stick_pose(const Pose& T_W_S, double t_s = -1.0);
  /// True when the segment from `from_W` to `to_W` meets no body other than `ignore`.
  bool clear_line(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                  std::optional<BodyId> ignore = std::nullopt) const {
    return !world_.occluded(from_W, to_W, ignore);
  }
  /// The first body between two points (for reports of what occludes).
  std::optional<BodyId> first_hit(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                                  std::optional<BodyId> ignore = std::nullopt) const {
    return world_.first_hit(from_W, to_W, ignore);
  }

  /// The body of controller `device` (1 or 2): its own diodes' rays ignore it.
  BodyId controller_body(int device) const { return controller_[device - 1]; }
  const WorldConfig& config() const { return config_; }
  const CollisionWorld& world() const { return world_; }
  /// Operator segments at the current stick pose (m, W), for tests and figures.
  struct OperatorPose {
    Eigen::Vector3d hip_W, neck_W, head_W;
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> arms_W;  ///< shoulder, hand
  };
  OperatorPose operator_pose(const Pose& T_W_S) const;

 private:
  WorldConfig config_;
  StickFrames stick_;
  CollisionWorld world_;
  BodyId pole_ = -1, crossbar_ = -1, housing_ = -1, torso_ = -1, head_ = -1;
  std::array<BodyId, 2> controller_{-1, -1};
  std::vector<BodyId> arms_;
  std::vector<BodyId> covers_;  ///< one per config cover
};

}  // namespace camstick::sim::world
