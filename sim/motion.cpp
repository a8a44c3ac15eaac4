#include "core/units.h"
#include "sim/motion.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "core/io/yaml_map.h"
#include "sim/random_streams.h"

namespace camstick::sim {
namespace {

constexpr double kDeg = units::kRadPerDeg;

/// Uniform cubic B-spline through a control polygon; C2 everywhere. Periodic splines
/// wrap the control points; open ones play the polygon forwards then backwards so that
/// any duration is covered without a stop.
class CubicBSpline {
 public:
  CubicBSpline(std::vector<Eigen::Vector3d> points, double knot_interval_s, bool periodic)
      : points_(std::move(points)), dt_(knot_interval_s), periodic_(periodic) {
    if (!periodic_) {
      // Ping-pong: P0..Pn-1, Pn-2..P1, then periodic over that closed polygon.
      for (int i = static_cast<int>(points_.size()) - 2; i >= 1; --i) points_.push_back(points_[i]);
    }
  }

  Eigen::Vector3d operator()(double t_s) const {
    const int n = static_cast<int>(points_.size());
    const double u = t_s / dt_;
    const double fl = std::floor(u);
    const double s = u - fl;
    const long i = static_cast<long>(fl);
    const auto P = [&](long k) { return points_[static_cast<size_t>(((k % n) + n) % n)]; };
    const double s2 = s * s, s3 = s2 * s;
    const double b0 = (1.0 - s) * (1.0 - s) * (1.0 - s) / 6.0;
    const double b1 = (3.0 * s3 - 6.0 * s2 + 4.0) / 6.0;
    const double b2 = (-3.0 * s3 + 3.0 * s2 + 3.0 * s + 1.0) / 6.0;
    const double b3 = s3 / 6.0;
    return b0 * P(i - 1) + b1 * P(i) + b2 * P(i + 1) + b3 * P(i + 2);
  }

 private:
  std::vector<Eigen::Vector3d> points_;
  double dt_;
  bool periodic_;
};

/// Knot interval (s) that makes the mean speed of the spline through `points` equal to
/// `speed_m_s`: the rounded corners are shorter than the polygon, so the knot interval
/// is set from the spline's own length (measured over one period at unit knot interval).
double knot_interval_for_mean_speed(const std::vector<Eigen::Vector3d>& points, bool periodic, double speed_m_s) {
  const CubicBSpline unit(points, 1.0, periodic);
  const long knots = periodic ? static_cast<long>(points.size()) : 2 * static_cast<long>(points.size()) - 2;
  const int steps_per_knot = 200;
  double length = 0.0;
  Eigen::Vector3d previous = unit(0.0);
  for (long k = 1; k <= knots * steps_per_knot; ++k) {
    const Eigen::Vector3d p = unit(static_cast<double>(k) / steps_per_knot);
    length += (p - previous).norm();
    previous = p;
  }
  return length / (static_cast<double>(knots) * speed_m_s);
}

/// Samples a polyline at (nearly) equal spacing <= `spacing_m`, keeping every vertex.
std::vector<Eigen::Vector3d> resample_polyline(const std::vector<Eigen::Vector3d>& vertices,
                                               double spacing_m, bool closed, double& step_m) {
  std::vector<Eigen::Vector3d> out;
  const size_t segments = closed ? vertices.size() : vertices.size() - 1;
  step_m = 0.0;
  double total = 0.0;
  long count = 0;
  for (size_t k = 0; k < segments; ++k) {
    const Eigen::Vector3d a = vertices[k];
    const Eigen::Vector3d b = vertices[(k + 1) % vertices.size()];
    const double length = (b - a).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / spacing_m - 1e-9)));
    for (int j = 0; j < pieces; ++j) out.push_back(a + (b - a) * (static_cast<double>(j) / pieces));
    total += length;
    count += pieces;
  }
  if (!closed) out.push_back(vertices.back());
  step_m = total / static_cast<double>(count);
  return out;
}

/// R = Rz(yaw) Ry(pitch) Rx(roll), each a sum of a constant and a sinusoid.
struct SinusoidalAttitude {
  Eigen::Vector3d base_rad = Eigen::Vector3d::Zero();       // roll, pitch, yaw
  Eigen::Vector3d amplitude_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d period_s = Eigen::Vector3d::Constant(30.0);
  Eigen::Vector3d phase_rad = Eigen::Vector3d::Zero();

  Eigen::Matrix3d operator()(double t) const {
    Eigen::Vector3d a;
    for (int k = 0; k < 3; ++k) {
      a[k] = base_rad[k] + amplitude_rad[k] * std::sin(2.0 * M_PI * t / period_s[k] + phase_rad[k]);
    }
    return (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
};

SinusoidalAttitude read_attitude(io::YamlMap& m) {
  SinusoidalAttitude att;
  const auto base = m.numbers("attitude_deg", 3, -360.0, 360.0);
  const auto amp = m.numbers("rotation_amplitude_deg", 3, 0.0, 90.0);
  const auto per = m.numbers("rotation_period_s", 3, 0.1, 1e5);
  for (int k = 0; k < 3; ++k) {
    att.base_rad[k] = base[k] * kDeg;
    att.amplitude_rad[k] = amp[k] * kDeg;
    att.period_s[k] = per[k];
    // Fixed, unequal phases: the three rotations do not peak together.
    att.phase_rad[k] = 0.7 * k;
  }
  return att;
}

class SplineMotion : public Motion {
 public:
  SplineMotion(std::string type, CubicBSpline path, SinusoidalAttitude attitude)
      : type_(std::move(type)), path_(std::move(path)), attitude_(attitude) {}
  Pose T_W_S(double t_s) const override { return se3::from_rt(attitude_(t_s), path_(t_s)); }
  std::string type() const override { return type_; }

 private:
  std::string type_;
  CubicBSpline path_;
  SinusoidalAttitude attitude_;
};

std::unique_ptr<Motion> make_square(io::YamlMap& m) {
  const Eigen::Vector3d center = m.vector3("center_W");
  const double edge = m.number("edge_m", 0.01, 100.0);
  const double speed = m.number("speed_m_s", 1e-4, 10.0);
  const double corner = m.number("corner_radius_m", 1e-3, edge / 2.0);
  const SinusoidalAttitude attitude = read_attitude(m);
  const double h = edge / 2.0;
  const std::vector<Eigen::Vector3d> corners = {
      center + Eigen::Vector3d(-h, -h, 0), center + Eigen::Vector3d(h, -h, 0),
      center + Eigen::Vector3d(h, h, 0), center + Eigen::Vector3d(-h, h, 0)};
  double step = 0.0;
  auto points = resample_polyline(corners, corner, true, step);
  const double knot_interval = knot_interval_for_mean_speed(points, true, speed);
  return std::make_unique<SplineMotion>("square", CubicBSpline(points, knot_interval, true), attitude);
}

std::unique_ptr<Motion> make_lawnmower(io::YamlMap& m) {
  const auto x_range = m.numbers("x_range_m", 2);
  const auto y_range = m.numbers("y_range_m", 2);
  const double z = m.number("height_m");
  const int lanes = static_cast<int>(m.integer("lanes", 2, 1000));
  const double speed = m.number("speed_m_s", 1e-4, 10.0);
  const double corner = m.number("corner_radius_m", 1e-3, 10.0);
  const SinusoidalAttitude attitude = read_attitude(m);
  if (!(x_range[1] > x_range[0])) m.fail("x_range_m", "not increasing", "[min, max] with min < max");
  if (!(y_range[1] > y_range[0])) m.fail("y_range_m", "not increasing", "[min, max] with min < max");
  std::vector<Eigen::Vector3d> vertices;
  for (int lane = 0; lane < lanes; ++lane) {
    const double y = y_range[0] + (y_range[1] - y_range[0]) * lane / (lanes - 1);
    const bool forward = lane % 2 == 0;
    vertices.emplace_back(forward ? x_range[0] : x_range[1], y, z);
    vertices.emplace_back(forward ? x_range[1] : x_range[0], y, z);
  }
  double step = 0.0;
  auto points = resample_polyline(vertices, corner, false, step);
  const double knot_interval = knot_interval_for_mean_speed(points, false, speed);
  return std::make_unique<SplineMotion>("lawnmower", CubicBSpline(points, knot_interval, false), attitude);
}

/// A smooth random scan: each axis is a sum of three sinusoids with seeded frequencies
/// and phases, scaled to stay inside the box.
class FreeScanMotion : public Motion {
 public:
  FreeScanMotion(io::YamlMap& m, std::uint64_t dataset_seed) {
    center_ = m.vector3("center_W");
    half_extent_ = m.vector3("half_extent_m");
    const double period = m.number("mean_period_s", 1.0, 1e5);
    yaw_amplitude_ = m.number("yaw_amplitude_deg", 0.0, 180.0) * kDeg;
    tilt_amplitude_ = m.number("tilt_amplitude_deg", 0.0, 60.0) * kDeg;
    std::mt19937_64 rng = make_stream(dataset_seed, "motion.free_scan", 0);
    for (auto& c : components_) {
      c.frequency_hz = (0.5 + uniform01(rng)) / period;
      c.phase_rad = 2.0 * M_PI * uniform01(rng);
    }
  }
  Pose T_W_S(double t) const override {
    Eigen::Vector3d p = center_;
    double angles[3] = {0, 0, 0};
    for (int axis = 0; axis < 6; ++axis) {
      double value = 0.0;
      for (int k = 0; k < 3; ++k) {
        const Component& c = components_[axis * 3 + k];
        value += std::sin(2.0 * M_PI * c.frequency_hz * t + c.phase_rad) / 3.0;
      }
      if (axis < 3) {
        p[axis] += half_extent_[axis] * value;
      } else {
        angles[axis - 3] = value * (axis == 5 ? yaw_amplitude_ : tilt_amplitude_);
      }
    }
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    return se3::from_rt(R, p);
  }
  std::string type() const override { return "free_scan"; }

 private:
  struct Component {
    double frequency_hz = 0.0, phase_rad = 0.0;
  };
  Eigen::Vector3d center_, half_extent_;
  double yaw_amplitude_ = 0.0, tilt_amplitude_ = 0.0;
  Component components_[18];
};

/// The hand-eye calibration motion, defined by the camera: it stays on a sphere sector
/// around the target (distance oscillating within [min, max]), looks at the target, and
/// rolls about its optical axis; so the stick rotates about three axes.
class HandEyeMotion : public Motion {
 public:
  HandEyeMotion(io::YamlMap& m, const Scenario& scenario)
      : T_W_B_(scenario.T_W_B), T_C_S_(scenario.stick.T_S_C.inverse()) {
    const auto distance = m.numbers("distance_range_m", 2, 0.05, 10.0);
    if (!(distance[1] >= distance[0])) {
      m.fail("distance_range_m", "decreasing", "[min, max] with min <= max");
    }
    distance_mid_ = 0.5 * (distance[0] + distance[1]);
    distance_amplitude_ = 0.5 * (distance[1] - distance[0]);
    view_B_ = m.vector3("view_direction_B").normalized();
    look_at_B_ = m.vector3("look_at_B");
    azimuth_amplitude_ = m.number("azimuth_amplitude_deg", 0.0, 90.0) * kDeg;
    elevation_amplitude_ = m.number("elevation_amplitude_deg", 0.0, 60.0) * kDeg;
    roll_amplitude_ = m.number("roll_amplitude_deg", 0.0, 90.0) * kDeg;
    const auto periods = m.numbers("periods_s", 4, 0.5, 1e5);
    for (int k = 0; k < 4; ++k) periods_[k] = periods[k];
  }

  Pose T_W_S(double t) const override {
    const auto wave = [&](int k, double phase) { return std::sin(2.0 * M_PI * t / periods_[k] + phase); };
    const Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d target_W = T_W_B_ * look_at_B_;
    const Eigen::Vector3d view_W = (T_W_B_.linear() * view_B_).normalized();
    // Rotate the viewing direction about the vertical (azimuth) and about the
    // horizontal axis perpendicular to it (elevation).
    const Eigen::Vector3d side_W = view_W.cross(up_W).normalized();
    const Eigen::Vector3d direction_W =
        Eigen::AngleAxisd(azimuth_amplitude_ * wave(0, 0.0), up_W) *
        (Eigen::AngleAxisd(elevation_amplitude_ * wave(1, 1.1), side_W) * view_W);
    const double distance = distance_mid_ + distance_amplitude_ * wave(2, 0.4);
    const Eigen::Vector3d p_W_C = target_W + distance * direction_W;
    const Eigen::Vector3d z_C = -direction_W;
    const Eigen::Vector3d x_C = z_C.cross(up_W).normalized();
    Eigen::Matrix3d R_W_C;
    R_W_C.col(0) = x_C;
    R_W_C.col(1) = z_C.cross(x_C);
    R_W_C.col(2) = z_C;
    R_W_C = R_W_C * Eigen::AngleAxisd(roll_amplitude_ * wave(3, 2.3), Eigen::Vector3d::UnitZ());
    return se3::from_rt(R_W_C, p_W_C) * T_C_S_;
  }
  std::string type() const override { return "handeye"; }

 private:
  Pose T_W_B_, T_C_S_;
  Eigen::Vector3d view_B_, look_at_B_;
  double distance_mid_ = 0.0, distance_amplitude_ = 0.0;
  double azimuth_amplitude_ = 0.0, elevation_amplitude_ = 0.0, roll_amplitude_ = 0.0;
  double periods_[4] = {1, 1, 1, 1};
};

class StaticMotion : public Motion {
 public:
  explicit StaticMotion(const Pose& T_W_S) : T_W_S_(T_W_S) {}
  Pose T_W_S(double) const override { return T_W_S_; }
  std::string type() const override { return "static"; }

 private:
  Pose T_W_S_;
};

}  // namespace

std::unique_ptr<Motion> make_motion(const Scenario& scenario, std::uint64_t dataset_seed) {
  const Section& section = scenario.motion;
  io::YamlMap m(section.params, section.file, section.prefix);
  m.string("type");
  std::unique_ptr<Motion> motion;
  if (section.kind == "square") {
    motion = make_square(m);
  } else if (section.kind == "lawnmower") {
    motion = make_lawnmower(m);
  } else if (section.kind == "free_scan") {
    motion = std::make_unique<FreeScanMotion>(m, dataset_seed);
  } else if (section.kind == "handeye") {
    motion = std::make_unique<HandEyeMotion>(m, scenario);
  } else if (section.kind == "static") {
    motion = std::make_unique<StaticMotion>(m.pose("T_W_S"));
  } else {
    m.fail("type", "'" + section.kind + "'", "square, handeye, lawnmower, free_scan or static");
  }
  m.finish();
  return motion;
}

namespace {

/// The 5-point central differences of kinematics() and GridKinematics: p[j + 2] the origin
/// at t + j h (m), phi[j + 2] = log(R(t)^T R(t + j h)) (rad; phi(s) = omega s + alpha s^2 / 2
/// + O(s^3) in the body frame, and phi[2] = 0 is not read).
Kinematics from_stencil(const Pose& T_W_F, const Eigen::Vector3d (&p)[5], const Eigen::Vector3d (&phi)[5], double h) {
  Kinematics out;
  out.T_W_F = T_W_F;
  out.v_W = (-p[4] + 8.0 * p[3] - 8.0 * p[1] + p[0]) / (12.0 * h);
  out.a_W = (-p[4] + 16.0 * p[3] - 30.0 * p[2] + 16.0 * p[1] - p[0]) / (12.0 * h * h);
  out.omega_F = (-phi[4] + 8.0 * phi[3] - 8.0 * phi[1] + phi[0]) / (12.0 * h);
  out.alpha_F = (-phi[4] + 16.0 * phi[3] + 16.0 * phi[1] - phi[0]) / (12.0 * h * h);
  return out;
}

}  // namespace

Kinematics kinematics(const Motion& motion, double t, const Pose& T_S_F) {
  constexpr double h = 1e-3;
  Pose T[5];
  for (int k = -2; k <= 2; ++k) T[k + 2] = motion.T_W_S(t + k * h) * T_S_F;
  const Eigen::Matrix3d Rt = T[2].linear().transpose();
  Eigen::Vector3d p[5], phi[5];
  for (int j = 0; j < 5; ++j) {
    p[j] = T[j].translation();
    phi[j] = j == 2 ? Eigen::Vector3d::Zero() : so3::log(Rt * T[j].linear());
  }
  return from_stencil(T[2], p, phi, h);
}

GridKinematics::GridKinematics(const Motion& motion, double rate_hz, const Pose& T_S_F)
    : motion_(motion), T_S_F_(T_S_F) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) throw std::invalid_argument("GridKinematics: rate must be positive");
  // The fewest stencil steps per period that keep h at most 1 ms (the 1e-9 absorbs the
  // rounding of 1 / (1e-3 rate) at rates that divide 1 kHz).
  substeps_ = std::max(1L, static_cast<long>(std::ceil(1.0 / (1e-3 * rate_hz) - 1e-9)));
  stencil_rate_hz_ = static_cast<double>(substeps_) * rate_hz;
}

GridKinematics::Point& GridKinematics::point(long n) {
  Point& p = ring_[((n % 8) + 8) % 8];
  if (!p.known || p.n != n) {
    // t = n / (m rate): a correctly rounded quotient, so the sample's own point is k / rate
    // (when m rate is exact, as for integer rates).
    p.n = n;
    p.known = true;
    p.has_log[0] = p.has_log[1] = false;
    p.T_W_F = motion_.T_W_S(static_cast<double>(n) / stencil_rate_hz_) * T_S_F_;
  }
  return p;
}

const Eigen::Vector3d& GridKinematics::log_to(long n, int steps) {
  const Eigen::Matrix3d R_ahead = point(n + steps).T_W_F.linear();
  Point& p = point(n);
  if (!p.has_log[steps - 1]) {
    p.log_to[steps - 1] = so3::log(p.T_W_F.linear().transpose() * R_ahead);
    p.has_log[steps - 1] = true;
  }
  return p.log_to[steps - 1];
}

Kinematics GridKinematics::at(long k) {
  const long n = k * substeps_;
  Eigen::Vector3d p[5];
  for (int j = -2; j <= 2; ++j) p[j + 2] = point(n + j).T_W_F.translation();
  // log(R^T) = -log(R) gives the backward logs from the earlier points' forward ones.
  const Eigen::Vector3d phi[5] = {-log_to(n - 2, 2), -log_to(n - 1, 1), Eigen::Vector3d::Zero(), log_to(n, 1),
                                  log_to(n, 2)};
  return from_stencil(point(n).T_W_F, p, phi, 1.0 / stencil_rate_hz_);
}

double mean_speed(const Motion& motion, double duration_s) {
  const int steps = std::max(10, static_cast<int>(duration_s * 100.0));
  double length = 0.0;
  Eigen::Vector3d previous = motion.T_W_S(0.0).translation();
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector3d p = motion.T_W_S(duration_s * i / steps).translation();
    length += (p - previous).norm();
    previous = p;
  }
  return length / duration_s;
}

}  // namespace camstick::sim
