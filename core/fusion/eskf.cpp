#include "core/fusion/eskf.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "core/fusion/chi_square.h"
#include "core/fusion/error_state_blocks.h"
#include "core/fusion/symmetrize.h"
#include "core/geometry/so3.h"

namespace camstick::fusion {

Eskf::Eskf(const FusionOptions& options)
    : options_(options),
      gate_threshold_(options.eskf.gate_probability >= 1.0
                          ? std::numeric_limits<double>::infinity()
                          : chi_square_quantile(options.eskf.gate_probability, 6.0)) {
  options_.validate();
}

Eskf::State Eskf::propagate(const State& x, double dt) {
  State y = x;
  y.p_W = x.p_W + x.v_W * dt + 0.5 * dt * dt * x.a_W;
  y.v_W = x.v_W + x.a_W * dt;
  y.R_W_C = x.R_W_C * so3::exp(x.omega_C * dt);
  return y;
}

Eskf::Matrix15 Eskf::transition(const State& x, double dt) {
  Matrix15 F = Matrix15::Identity();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  F.block<3, 3>(kP, kV) = dt * I;
  F.block<3, 3>(kP, kA) = 0.5 * dt * dt * I;
  F.block<3, 3>(kV, kA) = dt * I;
  // R_true' = R exp(dtheta) exp((omega + domega) dt) = R' exp(dtheta'):
  // dtheta' = exp(omega dt)^T dtheta + Jr(omega dt) dt domega to first order.
  const Eigen::Vector3d phi = x.omega_C * dt;
  F.block<3, 3>(kTheta, kTheta) = so3::exp(phi).transpose();
  F.block<3, 3>(kTheta, kOmega) = so3::right_jacobian(phi) * dt;
  return F;
}

// F = I plus a few 3x3 blocks (transition()): F P applies them to P's rows and A F^T to
// A's columns, a seventh of the work of dense 15x15 products. The 3x3 by 3x15 products
// are lazy (coefficient-based): Eigen's general product path costs more than their work.
namespace {

constexpr int kP = Eskf::kP, kTheta = Eskf::kTheta, kV = Eskf::kV, kOmega = Eskf::kOmega, kA = Eskf::kA;

struct TransitionBlocks {
  Eigen::Matrix3d Rt;  ///< dtheta' / dtheta = exp(omega dt)^T
  Eigen::Matrix3d J;   ///< dtheta' / domega = Jr(omega dt) dt
  double dt, h;        ///< dp' / dv = dv' / da = dt; dp' / da = h = dt^2 / 2
};

TransitionBlocks transition_blocks(const Eskf::State& x, double dt) {
  const Eigen::Vector3d phi = x.omega_C * dt;
  return {so3::exp(phi).transpose(), so3::right_jacobian(phi) * dt, dt, 0.5 * dt * dt};
}

Eskf::Matrix15 rows_times(const TransitionBlocks& b, const Eskf::Matrix15& P) {
  Eskf::Matrix15 A = P;
  A.middleRows<3>(kP) += b.dt * P.middleRows<3>(kV) + b.h * P.middleRows<3>(kA);
  A.middleRows<3>(kTheta) = b.Rt.lazyProduct(P.middleRows<3>(kTheta)) + b.J.lazyProduct(P.middleRows<3>(kOmega));
  A.middleRows<3>(kV) += b.dt * P.middleRows<3>(kA);
  return A;
}

Eskf::Matrix15 columns_times(const TransitionBlocks& b, const Eskf::Matrix15& A) {
  Eskf::Matrix15 B = A;
  B.middleCols<3>(kP) += b.dt * A.middleCols<3>(kV) + b.h * A.middleCols<3>(kA);
  B.middleCols<3>(kTheta) =
      A.middleCols<3>(kTheta).lazyProduct(b.Rt.transpose()) + A.middleCols<3>(kOmega).lazyProduct(b.J.transpose());
  B.middleCols<3>(kV) += b.dt * A.middleCols<3>(kA);
  return B;
}

}  // namespace

Eskf::Matrix15 Eskf::propagate_covariance(const State& x, const Matrix15& P, double dt, Matrix15* FP) {
  const TransitionBlocks b = transition_blocks(x, dt);
  const Matrix15 A = rows_times(b, P);
  if (FP) *FP = A;
  return columns_times(b, A);
}

Eskf::Matrix15 Eskf::process_noise(double dt) const {
  // Exact discretisation of white jerk (q_j) on [p, v, a] and of white angular
  // acceleration (q_a) on [theta, omega], per axis.
  const double qj = options_.eskf.jerk_psd_m2_s5, qa = options_.eskf.angular_acceleration_psd_rad2_s3;
  const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt, dt5 = dt4 * dt;
  Matrix15 Q = Matrix15::Zero();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Q.block<3, 3>(kP, kP) = qj * dt5 / 20.0 * I;
  Q.block<3, 3>(kP, kV) = Q.block<3, 3>(kV, kP) = qj * dt4 / 8.0 * I;
  Q.block<3, 3>(kP, kA) = Q.block<3, 3>(kA, kP) = qj * dt3 / 6.0 * I;
  Q.block<3, 3>(kV, kV) = qj * dt3 / 3.0 * I;
  Q.block<3, 3>(kV, kA) = Q.block<3, 3>(kA, kV) = qj * dt2 / 2.0 * I;
  Q.block<3, 3>(kA, kA) = qj * dt * I;
  Q.block<3, 3>(kTheta, kTheta) = qa * dt3 / 3.0 * I;
  Q.block<3, 3>(kTheta, kOmega) = Q.block<3, 3>(kOmega, kTheta) = qa * dt2 / 2.0 * I;
  Q.block<3, 3>(kOmega, kOmega) = qa * dt * I;
  return Q;
}

Eskf::State Eskf::boxplus(const State& x, const Vector15& dx) {
  State y;
  y.p_W = x.p_W + dx.segment<3>(kP);
  y.R_W_C = x.R_W_C * so3::exp(dx.segment<3>(kTheta));
  y.v_W = x.v_W + dx.segment<3>(kV);
  y.omega_C = x.omega_C + dx.segment<3>(kOmega);
  y.a_W = x.a_W + dx.segment<3>(kA);
  return y;
}

Eskf::Vector15 Eskf::boxminus(const State& a, const State& b) {
  Vector15 d;
  d.segment<3>(kP) = a.p_W - b.p_W;
  d.segment<3>(kTheta) = so3::log(b.R_W_C.transpose() * a.R_W_C);
  d.segment<3>(kV) = a.v_W - b.v_W;
  d.segment<3>(kOmega) = a.omega_C - b.omega_C;
  d.segment<3>(kA) = a.a_W - b.a_W;
  return d;
}

CameraEstimate Eskf::to_estimate(double t_s, const State& x, const Matrix15& P) {
  CameraEstimate e;
  e.t_s = t_s;
  e.T_W_C.linear() = x.R_W_C;
  e.T_W_C.translation() = x.p_W;
  // T_true = T exp([rho; phi]) has p_true = p + R rho to first order: rho = R^T dp.
  Matrix6d J = Matrix6d::Identity();
  J.topLeftCorner<3, 3>() = x.R_W_C.transpose();
  e.covariance = J * P.topLeftCorner<6, 6>() * J.transpose();
  e.valid = true;
  e.status = CameraEstimate::Status::kValid;
  return e;
}

void Eskf::set(double t_s, const State& x, const Matrix15& P) {
  t_s_ = t_s;
  x_ = x;
  P_ = P;
  initialized_ = true;
}

void Eskf::predict(double t_s) {
  if (!initialized_) return;
  const double dt = t_s - t_s_;
  if (!(dt > 0.0)) return;
  P_ = propagate_covariance(x_, P_, dt) + process_noise(dt);
  x_ = propagate(x_, dt);
  t_s_ = t_s;
}

void Eskf::start_from(const CameraMeasurement& z, const InitialSigma& s, State& x, Matrix15& P) {
  x = State{};
  x.R_W_C = z.T_W_C.linear();
  x.p_W = z.T_W_C.translation();
  P.setZero();
  const Matrix6d M = body_to_filter_error(x.R_W_C);
  P.topLeftCorner<6, 6>() = M * z.covariance * M.transpose();
  P.block<3, 3>(kV, kV).diagonal().setConstant(s.velocity_m_s * s.velocity_m_s);
  P.block<3, 3>(kOmega, kOmega).diagonal().setConstant(s.angular_velocity_rad_s * s.angular_velocity_rad_s);
  P.block<3, 3>(kA, kA).diagonal().setConstant(s.acceleration_m_s2 * s.acceleration_m_s2);
}

void Eskf::initialize(const CameraMeasurement& z) {
  start_from(z, options_.initial_sigma, x_, P_);
  t_s_ = z.t_s;
  initialized_ = true;
}

UpdateOutcome Eskf::update(const CameraMeasurement& z) {
  if (!initialized_) {
    initialize(z);
    return {UpdateOutcome::Status::kInitialized, 0.0};
  }
  Vector6d r;
  r.head<3>() = z.T_W_C.translation() - x_.p_W;
  r.tail<3>() = so3::log(x_.R_W_C.transpose() * z.T_W_C.linear());
  // H = [I 0; 0 Jl^-1(r_theta)] on (dp, dtheta), zero elsewhere.
  const Eigen::Matrix3d Jinv = so3::left_jacobian_inverse(r.tail<3>());
  Eigen::Matrix<double, 15, 6> PHt;
  PHt.leftCols<3>() = P_.middleCols<3>(kP);
  PHt.rightCols<3>() = P_.middleCols<3>(kTheta).lazyProduct(Jinv.transpose());
  // Measurement noise in residual coordinates: [R rho; phi].
  const Matrix6d M = body_to_filter_error(x_.R_W_C);
  Matrix6d S;
  S.topRows<3>() = PHt.middleRows<3>(kP);
  S.bottomRows<3>() = Jinv * PHt.middleRows<3>(kTheta);
  S += M * z.covariance * M.transpose();
  const Eigen::LLT<Matrix6d> llt(S);
  const double d2 = r.dot(llt.solve(r));
  if (!(d2 <= gate_threshold_)) return {UpdateOutcome::Status::kGated, d2};
  const Eigen::Matrix<double, 15, 6> K = llt.solve(PHt.transpose()).transpose();
  const Vector15 dx = K * r;
  P_ -= K * PHt.transpose();
  // Reset: the error is re-expressed about the corrected orientation,
  // dtheta+ = (I - hat(m)/2) dtheta - m for the injected m.
  const Eigen::Matrix3d G = Eigen::Matrix3d::Identity() - 0.5 * so3::hat(dx.segment<3>(kTheta));
  // (Evaluated first: a lazy product reads the rows it would be writing.)
  P_.middleRows<3>(kTheta) = G.lazyProduct(P_.middleRows<3>(kTheta)).eval();
  P_.middleCols<3>(kTheta) = P_.middleCols<3>(kTheta).lazyProduct(G.transpose()).eval();
  symmetrize(P_);
  x_ = boxplus(x_, dx);
  return {UpdateOutcome::Status::kAccepted, d2};
}

CameraEstimate Eskf::estimate(double t_s) const {
  const double dt = t_s - t_s_;
  if (!(dt > 0.0)) return to_estimate(t_s, x_, P_);
  return to_estimate(t_s, propagate(x_, dt), propagate_covariance(x_, P_, dt) + process_noise(dt));
}

}  // namespace camstick::fusion
