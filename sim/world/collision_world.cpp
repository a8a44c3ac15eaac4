#include "sim/world/collision_world.h"

#include <btBulletCollisionCommon.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace camstick::sim::world {
namespace {

btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

btTransform to_bt(const Pose& T) {
  const Eigen::Matrix3d R = T.linear();
  btMatrix3x3 basis(btScalar(R(0, 0)), btScalar(R(0, 1)), btScalar(R(0, 2)), btScalar(R(1, 0)),
                    btScalar(R(1, 1)), btScalar(R(1, 2)), btScalar(R(2, 0)), btScalar(R(2, 1)),
                    btScalar(R(2, 2)));
  return btTransform(basis, to_bt(T.translation()));
}

/// A frame whose z axis runs from a to b, centred between them.
Pose segment_frame(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Pose T = Pose::Identity();
  T.translation() = 0.5 * (a + b);
  const Eigen::Vector3d axis = b - a;
  if (axis.norm() > 1e-12) {
    T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
  }
  return T;
}

/// The closest hit, skipping one body.
struct SkippingRayCallback : btCollisionWorld::ClosestRayResultCallback {
  SkippingRayCallback(const btVector3& from, const btVector3& to, const btCollisionObject* skip)
      : ClosestRayResultCallback(from, to), skip_(skip) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (proxy->m_clientObject == skip_) return false;
    return ClosestRayResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* skip_;
};

}  // namespace

struct CollisionWorld::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::string> names;
  std::vector<double> capsule_lengths;  // < 0 for other shapes

  BodyId add(const std::string& name, std::unique_ptr<btCollisionShape> shape, const Pose& T, double length) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(to_bt(T));
    object->setUserIndex(static_cast<int>(objects.size()));
    world.addCollisionObject(object.get());
    shapes.push_back(std::move(shape));
    objects.push_back(std::move(object));
    names.push_back(name);
    capsule_lengths.push_back(length);
    return static_cast<BodyId>(objects.size() - 1);
  }

  ~Impl() {
    for (auto& object : objects) world.removeCollisionObject(object.get());
  }
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;

BodyId CollisionWorld::add_box(const std::string& name, const Pose& T_W_body, const Eigen::Vector3d& half_extents_m) {
  // No collision margin: a ray test must see the box's true faces.
  auto shape = std::make_unique<btBoxShape>(to_bt(half_extents_m));
  shape->setMargin(0);
  return impl_->add(name, std::move(shape), T_W_body, -1.0);
}

BodyId CollisionWorld::add_capsule(const std::string& name, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                                   double radius_m) {
  const double length = (b_W - a_W).norm();
  return impl_->add(name, std::make_unique<btCapsuleShapeZ>(btScalar(radius_m), btScalar(length)),
                    segment_frame(a_W, b_W), length);
}

BodyId CollisionWorld::add_cylinder(const std::string& name, const Pose& T_W_body, double radius_m, double length_m) {
  auto shape = std::make_unique<btCylinderShapeZ>(btVector3(btScalar(radius_m), btScalar(radius_m),
                                                            btScalar(0.5 * length_m)));
  return impl_->add(name, std::move(shape), T_W_body, -1.0);
}

void CollisionWorld::set_pose(BodyId body, const Pose& T_W_body) {
  btCollisionObject* object = impl_->objects.at(body).get();
  object->setWorldTransform(to_bt(T_W_body));
  impl_->world.updateSingleAabb(object);
}

void CollisionWorld::set_segment(BodyId body, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  if (impl_->capsule_lengths.at(body) < 0.0) {
    throw std::logic_error("set_segment on a body that is not a capsule: " + impl_->names[body]);
  }
  btCollisionObject* object = impl_->objects[body].get();
  const double length = (b_W - a_W).norm();
  // A Bullet capsule's length is fixed: an arm that stretches gets a new shape.
  if (std::abs(length - impl_->capsule_lengths[body]) > 1e-9) {
    const btScalar radius = static_cast<btCapsuleShapeZ*>(impl_->shapes[body].get())->getRadius();
    impl_->shapes[body] = std::make_unique<btCapsuleShapeZ>(radius, btScalar(length));
    object->setCollisionShape(impl_->shapes[body].get());
    impl_->capsule_lengths[body] = length;
  }
  object->setWorldTransform(to_bt(segment_frame(a_W, b_W)));
  impl_->world.updateSingleAabb(object);
}

std::optional<BodyId> CollisionWorld::first_hit(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                                                std::optional<BodyId> ignore) const {
  const btCollisionObject* skip = ignore ? impl_->objects.at(*ignore).get() : nullptr;
  const btVector3 from = to_bt(from_W), to = to_bt(to_W);
  SkippingRayCallback callback(from, to, skip);
  impl_->world.rayTest(from, to, callback);
  if (!callback.hasHit()) return std::nullopt;
  return callback.m_collisionObject->getUserIndex();
}

const std::string& CollisionWorld::name(BodyId body) const { return impl_->names.at(body); }
int CollisionWorld::body_count() const { return static_cast<int>(impl_->objects.size()); }

}  // namespace camstick::sim::world
