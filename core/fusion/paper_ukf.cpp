#include "core/fusion/paper_ukf.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "core/fusion/symmetrize.h"
#include "core/fusion/ukf_state.h"
#include "core/geometry/so3.h"

namespace camstick::fusion {
namespace {

/// exp of a rotation vector as a quaternion. Below 1e-2 rad (every step at tracking
/// rates) the series to theta^6 is exact in double precision (next term < 1e-22).
Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& phi) {
  const double t2 = phi.squaredNorm();
  double c, s;
  if (t2 < 1e-4) {
    c = 1.0 - t2 / 8.0 * (1.0 - t2 / 48.0 * (1.0 - t2 / 120.0));
    s = 0.5 * (1.0 - t2 / 24.0 * (1.0 - t2 / 80.0 * (1.0 - t2 / 168.0)));
  } else {
    const double theta = std::sqrt(t2);
    c = std::cos(0.5 * theta);
    s = std::sin(0.5 * theta) / theta;
  }
  return Eigen::Quaterniond(c, s * phi.x(), s * phi.y(), s * phi.z());
}

}  // namespace

PaperUkf::PaperUkf(const FusionOptions& options) : options_(options) {
  options_.validate();
  const PaperUkfOptions& u = options_.paper_ukf;
  const double lambda = u.alpha * u.alpha * (kN + u.kappa) - kN;
  spread_ = kN + lambda;
  wm_.setConstant(0.5 / spread_);
  wc_.setConstant(0.5 / spread_);
  wm_[0] = lambda / spread_;
  wc_[0] = wm_[0] + (1.0 - u.alpha * u.alpha + u.beta);
}

bool PaperUkf::draw_sigma_points(const Vector15& x, const Matrix15& P, SigmaPoints& X) const {
  const Eigen::LLT<Matrix15> llt(spread_ * P);
  if (llt.info() != Eigen::Success) return false;
  const Matrix15 L = llt.matrixL();
  X.col(0) = x;
  X.middleCols<kN>(1) = L.colwise() + x;
  X.rightCols<kN>() = (-L).colwise() + x;
  return true;
}

PaperUkf::SigmaPoints PaperUkf::sigma_points(const Vector15& x, const Matrix15& P) const {
  SigmaPoints X;
  if (!draw_sigma_points(x, P, X)) throw std::invalid_argument("paper-ukf: covariance not positive definite");
  return X;
}

PaperUkf::Vector15 PaperUkf::motion(const Vector15& x, double dt) {
  Vector15 y = x;
  const auto p = x.segment<3>(0), v = x.segment<3>(6), av = x.segment<3>(9), a = x.segment<3>(12);
  y.segment<3>(0) = p + v * dt + 0.5 * dt * dt * a;
  y.segment<3>(6) = v + a * dt;
  // av is in W, so the increment multiplies from the left: q_W_C' = exp(av dt) q_W_C.
  Eigen::Quaterniond q = quaternion_exp(av * dt) * quaternion_of_vector_part(x.segment<3>(3));
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  y.segment<3>(3) = q.vec();
  return y;
}

Vector6d PaperUkf::measurement_vector(const Pose& T_W_C, Matrix6d* J_z_xi) {
  Eigen::Quaterniond q(T_W_C.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  Vector6d z;
  z << T_W_C.translation(), q.vec();
  if (J_z_xi) {
    // p' = p + R rho; q' = q (1, phi/2) has vector part v + (w I + hat(v)) phi / 2.
    J_z_xi->setZero();
    J_z_xi->topLeftCorner<3, 3>() = T_W_C.linear();
    J_z_xi->bottomRightCorner<3, 3>() = 0.5 * (q.w() * Eigen::Matrix3d::Identity() + so3::hat(q.vec()));
  }
  return z;
}

void PaperUkf::predict(double t_s) {
  if (!initialized_) return;
  const double dt = t_s - t_s_;
  if (!(dt > 0.0)) return;
  SigmaPoints X;
  if (!draw_sigma_points(x_, P_, X)) {
    // Diverged (e.g. at the q_w = 0 singularity): start again from the next measurement.
    initialized_ = false;
    return;
  }
  for (int i = 0; i < kSigma; ++i) X.col(i) = motion(X.col(i), dt);
  x_.noalias() = X * wm_;
  const SigmaPoints D = X.colwise() - x_;
  P_.noalias() = D * wc_.asDiagonal() * D.transpose();
  P_.diagonal() += Eigen::Map<const Vector15>(options_.paper_ukf.process_noise_per_s.data()) * dt;
  symmetrize(P_);
  recover_real_part(x_.segment<3>(3));
  t_s_ = t_s;
}

void PaperUkf::initial_state(const Vector6d& zv, const Matrix6d& Rz, const InitialSigma& sigma, Vector15& x,
                             Matrix15& P) {
  x.setZero();
  x.head<6>() = zv;
  P.setZero();
  P.topLeftCorner<6, 6>() = Rz;
  P.block<3, 3>(6, 6).diagonal().setConstant(sigma.velocity_m_s * sigma.velocity_m_s);
  P.block<3, 3>(9, 9).diagonal().setConstant(sigma.angular_velocity_rad_s * sigma.angular_velocity_rad_s);
  P.block<3, 3>(12, 12).diagonal().setConstant(sigma.acceleration_m_s2 * sigma.acceleration_m_s2);
}

UpdateOutcome PaperUkf::update(const CameraMeasurement& z) {
  Matrix6d J;
  const Vector6d zv = measurement_vector(z.T_W_C, &J);
  const Matrix6d Rz = J * z.covariance * J.transpose();
  if (!initialized_) {
    initial_state(zv, Rz, options_.initial_sigma, x_, P_);
    t_s_ = z.t_s;
    initialized_ = true;
    return {UpdateOutcome::Status::kInitialized, 0.0};
  }
  // The measurement [p; q_xyz] is the first six state components, a linear function:
  // its unscented transform is exact and equals the Kalman update (sigma-point mean
  // x_top, covariance P_top, cross-covariance P[:, top]); the closed form is used
  // (tests/core/fusion/paper_ukf_test.cpp checks it against the sigma points).
  const Vector6d innovation = zv - x_.head<6>();
  const Matrix6d S = P_.topLeftCorner<6, 6>() + Rz;
  const Eigen::LLT<Matrix6d> llt(S);
  const Eigen::Matrix<double, kN, 6> PHt = P_.leftCols<6>();
  const Eigen::Matrix<double, kN, 6> K = llt.solve(PHt.transpose()).transpose();
  x_ += K * innovation;
  P_ -= K * PHt.transpose();
  symmetrize(P_);
  recover_real_part(x_.segment<3>(3));
  return {UpdateOutcome::Status::kAccepted, innovation.dot(llt.solve(innovation))};
}

CameraEstimate PaperUkf::estimate(double t_s) const {
  // At or before the state's time predict() changes nothing: no copy (the driver asks at
  // every sample's own stamp, after predicting to it).
  if (initialized_ && !(t_s - t_s_ > 0.0)) {
    return estimate_from_vector_part_state(t_s, x_.head<3>(), x_.segment<3>(3), P_.topLeftCorner<6, 6>());
  }
  PaperUkf copy = *this;
  copy.predict(t_s);
  if (!copy.initialized_) {
    CameraEstimate diverged;
    diverged.t_s = t_s;
    return diverged;  // not valid: nothing to report
  }
  return estimate_from_vector_part_state(t_s, copy.x_.head<3>(), copy.x_.segment<3>(3), copy.P_.topLeftCorner<6, 6>());
}

}  // namespace camstick::fusion
