#pragma once
/// Motions of the stick: smooth (C2 or better) trajectories T_W_S(t) of the stick body
/// frame S in the world W, built from the scenario's `motion:` section. Types:
/// - `square`: the paper's evaluation square (edge ~1 m, rounded corners, a mean speed
///   of e.g. 56.8 mm/s, constant on the edges), with sinusoidal rotations about all
///   three axes;
/// - `handeye`: the calibration motion: the camera keeps the target in view at 0.3-1 m
///   while rotating about three axes;
/// - `lawnmower`: parallel lanes over the tank, as AUV surveys fly them (mean speed
///   given), back and forth;
/// - `free_scan`: a smooth random 3D scan of the tank volume;
/// - `static`: the stick at rest (for noise studies).
/// Velocities and accelerations are ground truth too (kinematics()).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/types.h"
#include "sim/scenario.h"

namespace camstick::sim {

/// Ground-truth kinematics of a frame at one time: pose, linear velocity and
/// acceleration of the origin in W (m/s, m/s^2), angular velocity and acceleration in
/// the body frame (rad/s, rad/s^2).
struct Kinematics {
  Pose T_W_F = Pose::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_F = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_F = Eigen::Vector3d::Zero();
};

class Motion {
 public:
  virtual ~Motion() = default;
  /// Pose of the stick T_W_S at time t_s (s, from 0 to duration).
  virtual Pose T_W_S(double t_s) const = 0;
  /// Name of the motion type.
  virtual std::string type() const = 0;
};

/// Builds the motion of dataset `dataset_seed` of a scenario (InputError on a bad
/// `motion:` section). Only `free_scan` draws from the seed (stream "motion").
std::unique_ptr<Motion> make_motion(const Scenario& scenario, std::uint64_t dataset_seed);

/// The motion's path length per unit of its own time is not constant on rounded
/// corners; this is the mean speed over [0, duration_s] of the stick origin (m/s).
double mean_speed(const Motion& motion, double duration_s);

/// Kinematics of frame F rigidly attached to S at T_S_F, by 5-point central differences
/// of the (C-infinity or C2 cubic-spline) pose curve with step 1 ms; truncation error
/// below 1e-9 m/s for the motions here.
Kinematics kinematics(const Motion& motion, double t_s, const Pose& T_S_F = Pose::Identity());

/// kinematics() along the uniform grid t_k = k / rate_hz (k = 0, 1, ...: an IMU's or the
/// tracker's stamps), with the same 5-point stencil on the step h = 1 / (m rate_hz), m
/// the fewest substeps that keep h at most 1 ms (above 1 kHz, h is the sample period).
/// Neighbouring stamps share stencil points, so each pose and each relative rotation of
/// the stencil is computed once: at 1 kHz (h = the sample period) one pose and two
/// rotation logarithms per sample instead of five and four. Where h is kinematics()' 1 ms
/// (rates that divide 1 kHz) the two agree to rounding; elsewhere to the stencils'
/// truncation error (tests/sim/motion_test.cpp).
class GridKinematics {
 public:
  GridKinematics(const Motion& motion, double rate_hz, const Pose& T_S_F = Pose::Identity());
  /// The kinematics at t_k = k / rate_hz (s). Any k; the points are shared when k grows
  /// by one from call to call.
  Kinematics at(long k);

 private:
  /// Stencil point n (at t = n h): its pose and the rotation logs to the next two points.
  struct Point {
    long n = 0;
    bool known = false;
    bool has_log[2] = {false, false};
    Pose T_W_F;
    Eigen::Vector3d log_to[2];  ///< log(R_n^T R_{n+1}), log(R_n^T R_{n+2}) (rad)
  };
  Point& point(long n);
  /// log(R_n^T R_{n+steps}) for steps 1 or 2 (rad).
  const Eigen::Vector3d& log_to(long n, int steps);

  const Motion& motion_;
  Pose T_S_F_;
  long substeps_ = 1;          ///< stencil steps per sample period (m)
  double stencil_rate_hz_ = 0.0;  ///< 1 / h
  Point ring_[8];              ///< the stencil points n - 2 .. n + 2 of the latest sample
};

}  // namespace camstick::sim
