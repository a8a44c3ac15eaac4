#pragma once
/// A static Bullet collision world (btCollisionWorld, no dynamics) of boxes, capsules
/// and cylinders, for line-of-sight tests: is the segment between two points blocked?
/// Bodies are named and can be moved (set_pose) between queries, as the operator and the
/// stick move. Bullet stays behind this header (pimpl), so includers do not see it.
/// Units: metres; poses T_W_body of the body's centre in the world W.
#include <memory>
#include <optional>
#include <string>

#include "core/geometry/types.h"

namespace camstick::sim::world {

/// Index of a body in its CollisionWorld.
using BodyId = int;

class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// A box with half extents (m) along its own axes, centred at T_W_body.
  BodyId add_box(const std::string& name, const Pose& T_W_body, const Eigen::Vector3d& half_extents_m);
  /// A capsule of `radius_m` around the segment [a_W, b_W] (m).
  BodyId add_capsule(const std::string& name, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                     double radius_m);
  /// A cylinder of `radius_m` and `length_m` along the body's z axis, centred at T_W_body.
  BodyId add_cylinder(const std::string& name, const Pose& T_W_body, double radius_m, double length_m);

  /// Moves a box or cylinder to T_W_body.
  void set_pose(BodyId body, const Pose& T_W_body);
  /// Moves a capsule to the segment [a_W, b_W] (m); its length follows the segment.
  void set_segment(BodyId body, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W);

  /// The first body hit by the segment from `from_W` to `to_W`, ignoring `ignore`
  /// (e.g. the body a photodiode sits on), or nullopt when the segment is free.
  std::optional<BodyId> first_hit(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                                  std::optional<BodyId> ignore = std::nullopt) const;
  bool occluded(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                std::optional<BodyId> ignore = std::nullopt) const {
    return first_hit(from_W, to_W, ignore).has_value();
  }

  const std::string& name(BodyId body) const;
  int body_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace camstick::sim::world
