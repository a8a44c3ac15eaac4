#include "core/fusion/eskf_gm.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/fusion/error_state_blocks.h"
#include "core/fusion/symmetrize.h"
#include "core/geometry/so3.h"

namespace camstick::fusion {

namespace {
constexpr int kP = Eskf::kP, kTheta = Eskf::kTheta;
}  // namespace

EskfGm::EskfGm(const FusionOptions& options)
    : motion_(options),
      tau_s_(options.controller_noise.correlation_time_s),
      white_fraction_(options.controller_noise.white_fraction) {
  require_correlated_error_model(options, "eskf-gm", "eskf");
}

EskfGm::State EskfGm::propagate(const State& x, double dt) const {
  State y = x;
  y.motion = Eskf::propagate(x.motion, dt);
  y.e *= std::exp(-dt / tau_s_);
  return y;
}

EskfGm::MatrixN EskfGm::propagate_covariance(const State& x, const MatrixN& P, double dt, MatrixN* FP) const {
  const double a = std::exp(-dt / tau_s_);
  const Eskf::Matrix15 F = Eskf::transition(x.motion, dt);
  MatrixN out;
  Eskf::Matrix15 FP_motion;
  out.topLeftCorner<15, 15>() = Eskf::propagate_covariance(x.motion, P.topLeftCorner<15, 15>(), dt, &FP_motion);
  const Eigen::Matrix<double, 15, 12> F_cross = F * P.topRightCorner<15, 12>();  // F P_xe
  out.topRightCorner<15, 12>() = a * F_cross;
  out.bottomLeftCorner<12, 15>() = out.topRightCorner<15, 12>().transpose();
  out.bottomRightCorner<12, 12>() = (a * a) * P.bottomRightCorner<12, 12>();
  if (FP) {
    // F = diag(F_motion, a I): F P by rows.
    FP->topLeftCorner<15, 15>() = FP_motion;
    FP->topRightCorner<15, 12>() = F_cross;
    FP->bottomRows<12>() = a * P.bottomRows<12>();
  }
  return out;
}

EskfGm::MatrixN EskfGm::process_noise(const State& x, double dt) const {
  const double a = std::exp(-dt / tau_s_);
  MatrixN Q = MatrixN::Zero();
  Q.topLeftCorner<15, 15>() = motion_.process_noise(dt);
  Q.block<6, 6>(kE1, kE1) = (1.0 - a * a) * x.sigma[0];
  Q.block<6, 6>(kE2, kE2) = (1.0 - a * a) * x.sigma[1];
  return Q;
}

EskfGm::State EskfGm::boxplus(const State& x, const VectorN& dx) {
  State y = x;
  y.motion = Eskf::boxplus(x.motion, dx.head<15>());
  y.e += dx.tail<12>();
  return y;
}

EskfGm::VectorN EskfGm::boxminus(const State& a, const State& b) {
  VectorN d;
  d.head<15>() = Eskf::boxminus(a.motion, b.motion);
  d.tail<12>() = a.e - b.e;
  return d;
}

CameraEstimate EskfGm::to_estimate(double t_s, const State& x, const MatrixN& P) {
  return Eskf::to_estimate(t_s, x.motion, P.topLeftCorner<15, 15>());
}

void EskfGm::initialize(const CameraMeasurement& z) {
  x_ = State{};
  P_.setZero();
  Eskf::Matrix15 P_motion;
  Eskf::start_from(z, motion_.options().initial_sigma, x_.motion, P_motion);
  P_.topLeftCorner<15, 15>() = P_motion;
  // Both errors start at their stationary covariance, uncorrelated; the other controller's
  // is this sample's until its own first sample replaces it (update(); only that error's
  // own estimate before then is not a Markov step for the smoother, not the pose's).
  const Matrix6d sigma = (1.0 - white_fraction_) * z.covariance;
  x_.sigma = {sigma, sigma};
  seen_ = {false, false};
  seen_[z.device - 1] = true;
  P_.block<6, 6>(kE1, kE1) = sigma;
  P_.block<6, 6>(kE2, kE2) = sigma;
  // The pose starts at the sample, so its error is minus the sample's, -M (e_i + w) with
  // M = diag(R, I): covariance M (Sigma + W) M^T = M covariance M^T (start_from), cross
  // -M Sigma.
  const Matrix6d M = body_to_filter_error(x_.motion.R_W_C);
  const int k = kE1 + 6 * (z.device - 1);
  P_.block<6, 6>(0, k) = -M * sigma;
  P_.block<6, 6>(k, 0) = P_.block<6, 6>(0, k).transpose();
  t_s_ = z.t_s;
  initialized_ = true;
}

void EskfGm::predict(double t_s) {
  if (!initialized_) return;
  const double dt = t_s - t_s_;
  if (!(dt > 0.0)) return;
  P_ = propagate_covariance(x_, P_, dt) + process_noise(x_, dt);
  x_ = propagate(x_, dt);
  t_s_ = t_s;
}

UpdateOutcome EskfGm::update(const CameraMeasurement& z) {
  if (!initialized_) {
    initialize(z);
    return {UpdateOutcome::Status::kInitialized, 0.0};
  }
  const int i = z.device - 1, k = kE1 + 6 * i;
  const Matrix6d sigma = (1.0 - white_fraction_) * z.covariance;
  if (!seen_[i]) {
    // Its first sample: its error, in no measurement so far, is uncorrelated with the
    // rest; its prior becomes its own stationary covariance.
    restart_error_block(P_, k, sigma);
    x_.e.segment<6>(6 * i).setZero();
    x_.sigma[i] = sigma;
    seen_[i] = true;
  }
  const Eigen::Matrix3d& R = x_.motion.R_W_C;
  const Eigen::Vector3d r_theta = so3::log(R.transpose() * z.T_W_C.linear());
  Vector6d r;
  r.head<3>() = z.T_W_C.translation() - x_.motion.p_W - R * x_.e.segment<3>(6 * i);
  r.tail<3>() = r_theta - x_.e.segment<3>(6 * i + 3);
  // H: the position rows take dp (I) and rho_i (R); the rotation rows take dtheta
  // (Jl^-1(r_theta)) and phi_i (Jr^-1(r_theta)), the two sides of log(exp(dtheta) exp(phi)).
  const Eigen::Matrix3d Jl_inv = so3::left_jacobian_inverse(r_theta);
  const Eigen::Matrix3d Jr_inv = so3::right_jacobian_inverse(r_theta);
  Eigen::Matrix<double, kN, 6> PHt;
  PHt.leftCols<3>() = P_.middleCols<3>(kP) + P_.middleCols<3>(k) * R.transpose();
  PHt.rightCols<3>() = P_.middleCols<3>(kTheta) * Jl_inv.transpose() + P_.middleCols<3>(k + 3) * Jr_inv.transpose();
  Matrix6d S;
  S.topRows<3>() = PHt.middleRows<3>(kP) + R * PHt.middleRows<3>(k);
  S.bottomRows<3>() = Jl_inv * PHt.middleRows<3>(kTheta) + Jr_inv * PHt.middleRows<3>(k + 3);
  if (white_fraction_ > 0.0) {
    // The white part in residual coordinates [R rho; phi], as eskf's measurement noise.
    const Matrix6d M = body_to_filter_error(R);
    S += white_fraction_ * (M * z.covariance * M.transpose());
  }
  const Eigen::LLT<Matrix6d> llt(S);
  const double d2 = r.dot(llt.solve(r));
  if (!(d2 <= motion_.gate_threshold())) return {UpdateOutcome::Status::kGated, d2};
  const Eigen::Matrix<double, kN, 6> K = llt.solve(PHt.transpose()).transpose();
  const VectorN dx = K * r;
  P_ -= K * PHt.transpose();
  // Reset about the corrected orientation, as eskf: dtheta+ = (I - hat(m)/2) dtheta - m.
  const Eigen::Matrix3d G = Eigen::Matrix3d::Identity() - 0.5 * so3::hat(dx.segment<3>(kTheta));
  P_.middleRows<3>(kTheta) = (G * P_.middleRows<3>(kTheta)).eval();
  P_.middleCols<3>(kTheta) = (P_.middleCols<3>(kTheta) * G.transpose()).eval();
  symmetrize(P_);
  x_ = boxplus(x_, dx);
  x_.sigma[i] = sigma;  // the process noise of this controller's error from now on
  return {UpdateOutcome::Status::kAccepted, d2};
}

CameraEstimate EskfGm::estimate(double t_s) const {
  const double dt = t_s - t_s_;
  if (!(dt > 0.0)) return to_estimate(t_s, x_, P_);
  const Eskf::Matrix15 P_motion = P_.topLeftCorner<15, 15>();
  return Eskf::to_estimate(t_s, Eskf::propagate(x_.motion, dt),
                           Eskf::propagate_covariance(x_.motion, P_motion, dt) + motion_.process_noise(dt));
}

}  // namespace camstick::fusion
