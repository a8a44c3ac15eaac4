#include "core/fusion/imu_navigation.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/fusion/error_state_blocks.h"
#include "core/fusion/symmetrize.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::fusion {

template <int K>
void BasicImuNavigation<K>::initialize(double t_s, const Pose& T_W_I, const Matrix6d& covariance_I) {
  x_ = State{};
  x_.R_W_I = T_W_I.linear();
  x_.p_W = T_W_I.translation();
  P_.setZero();
  const Matrix6d M = body_to_filter_error(x_.R_W_I);
  const Matrix6d c = M * covariance_I * M.transpose();
  P_.template block<3, 3>(kP, kP) = c.topLeftCorner<3, 3>();
  P_.template block<3, 3>(kP, kTheta) = c.topRightCorner<3, 3>();
  P_.template block<3, 3>(kTheta, kP) = c.bottomLeftCorner<3, 3>();
  P_.template block<3, 3>(kTheta, kTheta) = c.bottomRightCorner<3, 3>();
  P_.template block<3, 3>(kV, kV) = std::pow(noise_.initial_velocity_sigma, 2) * Eigen::Matrix3d::Identity();
  P_.template block<3, 3>(kBg, kBg) = std::pow(noise_.initial_gyro_bias_sigma, 2) * Eigen::Matrix3d::Identity();
  P_.template block<3, 3>(kBa, kBa) = std::pow(noise_.initial_accel_bias_sigma, 2) * Eigen::Matrix3d::Identity();
  for (int k = 0; k < K; ++k) P_.template block<6, 6>(kE + 6 * k, kE + 6 * k) = sigma_[k];
  t_s_ = t_s;
  initialized_ = true;
}

template <int K>
void BasicImuNavigation<K>::check_source(int k) {
  if (k < 0 || k >= K) {
    throw std::out_of_range("ImuNavigation: no error state " + std::to_string(k) + " (it has " + std::to_string(K) +
                            ")");
  }
}

template <int K>
void BasicImuNavigation<K>::set_error_sigma(int k, const Matrix6d& sigma) {
  check_source(k);
  if constexpr (K > 0) sigma_[static_cast<size_t>(k)] = sigma;
}

template <int K>
void BasicImuNavigation<K>::restart_error(int k, const Matrix6d& sigma, Transition* transition) {
  check_source(k);
  if constexpr (K > 0) {
    restart_error_block(P_, kE + 6 * k, sigma);
    x_.e.template segment<6>(6 * k).setZero();
    sigma_[k] = sigma;
    if (transition) {
      // The new e_k depends on nothing before: a transition with zero rows and Sigma_k as noise.
      transition->Phi.template middleRows<6>(kE + 6 * k).setZero();
      transition->restarted[k] = true;
      transition->restart_sigma[k] = sigma;
      if (transition->corrected) {  // after the kept prior: the prior restarts too
        restart_error_block(transition->P_prior, kE + 6 * k, sigma);
        transition->x_prior.e.template segment<6>(6 * k).setZero();
      }
    }
  }
}

template <int K>
void BasicImuNavigation<K>::correlate_start_with_error(int k, const Pose& T_I_X) {
  check_source(k);
  if constexpr (K > 0) {
    // The start pose is the measurement's, T_W_I = T_W_X_meas T_X_I, so I's body-frame
    // error is -Ad(T_I_X) (e_k + w): its covariance with e_k is -Ad Sigma_k, moved by
    // diag(R, I) to the filter's coordinates.
    const Matrix6d cross = -body_to_filter_error(x_.R_W_I) * se3::adjoint(T_I_X) * sigma_[k];
    const int e = kE + 6 * k;
    P_.template block<3, 6>(kP, e) = cross.topRows<3>();
    P_.template block<3, 6>(kTheta, e) = cross.bottomRows<3>();
    P_.template block<6, 3>(e, kP) = cross.topRows<3>().transpose();
    P_.template block<6, 3>(e, kTheta) = cross.bottomRows<3>().transpose();
  }
}

template <int K>
auto BasicImuNavigation<K>::transition_times(const MatrixN& M, double dt, const Eigen::Matrix3d& F_p_theta,
                                             const Eigen::Matrix3d& F_v_theta, const Eigen::Matrix3d& F_v_ba,
                                             const Eigen::Matrix3d& F_theta_theta, [[maybe_unused]] double a)
    -> MatrixN {
  MatrixN A = M;  // F M, by row blocks
  A.template middleRows<3>(kP) +=
      dt * M.template middleRows<3>(kV) + F_p_theta.lazyProduct(M.template middleRows<3>(kTheta));
  A.template middleRows<3>(kV) +=
      F_v_theta.lazyProduct(M.template middleRows<3>(kTheta)) + F_v_ba.lazyProduct(M.template middleRows<3>(kBa));
  A.template middleRows<3>(kTheta) =
      F_theta_theta.lazyProduct(M.template middleRows<3>(kTheta)) - dt * M.template middleRows<3>(kBg);
  if constexpr (K > 0) A.template bottomRows<6 * K>() *= a;
  return A;
}

template <int K>
void BasicImuNavigation<K>::propagate(double t_s, Transition* transition) {
  if (!initialized_ || !has_imu_ || !(t_s > t_s_)) {
    if (initialized_ && t_s > t_s_) t_s_ = t_s;  // without an IMU sample nothing moves
    return;
  }
  const double dt = t_s - t_s_;
  const Eigen::Vector3d omega = imu_.gyro_rad_s - x_.b_g;
  const Eigen::Vector3d f = imu_.accel_m_s2 - x_.b_a;
  const Eigen::Vector3d g(0.0, 0.0, -kGravity_m_s2);
  const Eigen::Matrix3d R = x_.R_W_I;
  const Eigen::Vector3d a_W = R * f + g;
  x_.p_W += x_.v_W * dt + 0.5 * a_W * dt * dt;
  x_.v_W += a_W * dt;
  x_.R_W_I = so3::project_to_rotation(R * so3::exp(omega * dt));

  // Continuous error dynamics: dp' = dv, dv' = -R hat(f) dtheta - R db_a,
  // dtheta' = -hat(omega) dtheta - db_g; biases random walks; the measurement errors
  // decay by a. F = I + the blocks below, and P <- F P F^T + Q is formed block by block:
  // F has five non-zero off-diagonal blocks, and the dense 15 x 15 products cost several
  // times more at 1 kHz.
  const Eigen::Matrix3d Rf = R * so3::hat(f);
  const Eigen::Matrix3d F_p_theta = -0.5 * dt * dt * Rf, F_v_theta = -dt * Rf, F_v_ba = -dt * R;
  const Eigen::Matrix3d F_theta_theta = so3::exp(-omega * dt);  // F_p_v = dt I, F_theta_bg = -dt I
  const double a = K > 0 ? std::exp(-dt / tau_s_) : 1.0;        // the errors' decay
  const MatrixN A = transition_times(P_, dt, F_p_theta, F_v_theta, F_v_ba, F_theta_theta, a);  // F P
  if (transition)
    transition->Phi = transition_times(transition->Phi, dt, F_p_theta, F_v_theta, F_v_ba, F_theta_theta, a);
  P_ = A;  // (F P) F^T, by column blocks
  P_.template middleCols<3>(kP) +=
      dt * A.template middleCols<3>(kV) + A.template middleCols<3>(kTheta).lazyProduct(F_p_theta.transpose());
  P_.template middleCols<3>(kV) += A.template middleCols<3>(kTheta).lazyProduct(F_v_theta.transpose()) +
                                   A.template middleCols<3>(kBa).lazyProduct(F_v_ba.transpose());
  P_.template middleCols<3>(kTheta) =
      A.template middleCols<3>(kTheta).lazyProduct(F_theta_theta.transpose()) - dt * A.template middleCols<3>(kBg);
  // Q: the velocity random walk integrated into position (the exact white-acceleration
  // blocks), the angle random walk and the biases' random walks.
  const double sa2 = std::pow(noise_.accel_noise_density, 2), sg2 = std::pow(noise_.gyro_noise_density, 2);
  P_.template block<3, 3>(kP, kP).diagonal().array() += sa2 * dt * dt * dt / 3.0;
  P_.template block<3, 3>(kP, kV).diagonal().array() += sa2 * dt * dt / 2.0;
  P_.template block<3, 3>(kV, kP).diagonal().array() += sa2 * dt * dt / 2.0;
  P_.template block<3, 3>(kV, kV).diagonal().array() += sa2 * dt;
  P_.template block<3, 3>(kTheta, kTheta).diagonal().array() += sg2 * dt;
  P_.template block<3, 3>(kBg, kBg).diagonal().array() += std::pow(noise_.gyro_bias_walk, 2) * dt;
  P_.template block<3, 3>(kBa, kBa).diagonal().array() += std::pow(noise_.accel_bias_walk, 2) * dt;
  if constexpr (K > 0) {
    P_.template rightCols<6 * K>() *= a;
    for (int k = 0; k < K; ++k) P_.template block<6, 6>(kE + 6 * k, kE + 6 * k) += (1.0 - a * a) * sigma_[k];
    x_.e *= a;
  }
  symmetrize(P_);
  t_s_ = t_s;
}

template <int K>
Pose BasicImuNavigation<K>::T_W_I() const {
  return se3::from_rt(x_.R_W_I, x_.p_W);
}

// The measurement of X = I T_I_X has the Jacobian H = Ad(T_I_X^-1) [R^T at the position
// columns; I at the angle columns] (the body-frame error of I is [R^T dp; dtheta]), plus
// I at its source's error columns. Six (or twelve) of the columns are non-zero, so the
// products below take H apart instead of multiplying by it: the dense 6 x 15 and 15 x 15
// products were most of imu-eskf's time.

template <int K>
auto BasicImuNavigation<K>::times_jacobian_transpose(const MatrixN& M, const Matrix6d& Ad, int error) const
    -> MatrixN6 {
  MatrixN6 MS;  // M S^T
  MS.template leftCols<3>() = M.template middleCols<3>(kP).lazyProduct(x_.R_W_I);
  MS.template rightCols<3>() = M.template middleCols<3>(kTheta);
  MatrixN6 out = MS.lazyProduct(Ad.transpose());
  if constexpr (K > 0) {
    if (error != kNoError) out += M.template middleCols<6>(kE + 6 * error);
  }
  return out;
}

template <int K>
Matrix6d BasicImuNavigation<K>::jacobian_times(const MatrixN6& M, const Matrix6d& Ad, int error) const {
  Matrix6d SM;  // S M
  SM.topRows<3>() = x_.R_W_I.transpose().lazyProduct(M.template middleRows<3>(kP));
  SM.bottomRows<3>() = M.template middleRows<3>(kTheta);
  Matrix6d out = Ad.lazyProduct(SM);
  if constexpr (K > 0) {
    if (error != kNoError) out += M.template middleRows<6>(kE + 6 * error);
  }
  return out;
}

template <int K>
Vector6d BasicImuNavigation<K>::residual(const Pose& T_W_X, const Pose& T_I_X, int error) const {
  Vector6d r = se3::log((T_W_I() * T_I_X).inverse() * T_W_X);
  if constexpr (K > 0) {
    if (error != kNoError) r -= x_.e.template segment<6>(6 * error);
  }
  return r;
}

template <int K>
double BasicImuNavigation<K>::mahalanobis2(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X,
                                           int error) const {
  if (error != kNoError) check_source(error);
  const Matrix6d Ad = se3::adjoint(T_I_X.inverse());
  const Matrix6d S = jacobian_times(times_jacobian_transpose(P_, Ad, error), Ad, error) + covariance_X;
  const Vector6d r = residual(T_W_X, T_I_X, error);
  return r.dot(S.ldlt().solve(r));
}

template <int K>
double BasicImuNavigation<K>::update(const Pose& T_W_X, const Matrix6d& covariance_X, const Pose& T_I_X, int error,
                                     Transition* transition) {
  if (error != kNoError) check_source(error);
  if (transition && !transition->corrected) {
    transition->x_prior = x_;
    transition->P_prior = P_;
    transition->corrected = true;
  }
  const Matrix6d Ad = se3::adjoint(T_I_X.inverse());
  const MatrixN6 PHt = times_jacobian_transpose(P_, Ad, error);
  const Matrix6d S = jacobian_times(PHt, Ad, error) + covariance_X;
  const Vector6d r = residual(T_W_X, T_I_X, error);
  const Eigen::LDLT<Matrix6d> ldlt(S);
  const double d2 = r.dot(ldlt.solve(r));
  const MatrixN6 K_gain = ldlt.solve(PHt.transpose()).transpose();  // P H^T S^-1
  // Joseph form, (I - K H) P (I - K H)^T + K R K^T, keeps P symmetric positive definite;
  // with A = (I - K H) P = P - K (P H^T)^T it is A - (A H^T - K R) K^T. H is the one of
  // the state before the correction, so P is updated first.
  const MatrixN A = P_ - K_gain.lazyProduct(PHt.transpose());
  P_ = A - (times_jacobian_transpose(A, Ad, error) - K_gain.lazyProduct(covariance_X)).lazyProduct(K_gain.transpose());
  x_ = boxplus(x_, K_gain * r);
  symmetrize(P_);
  return d2;
}

template <int K>
Matrix6d BasicImuNavigation<K>::pose_covariance(const Pose& T_I_X) const {
  const Matrix6d Ad = se3::adjoint(T_I_X.inverse());
  return jacobian_times(times_jacobian_transpose(P_, Ad, kNoError), Ad, kNoError);
}

template <int K>
void BasicImuNavigation<K>::restore(double t_s, const State& x, const MatrixN& P) {
  x_ = x;
  P_ = P;
  t_s_ = t_s;
  initialized_ = true;
}

template <int K>
auto BasicImuNavigation<K>::boxplus(const State& x, const VectorN& dx) -> State {
  State out = x;
  out.p_W += dx.template segment<3>(kP);
  out.v_W += dx.template segment<3>(kV);
  out.R_W_I = so3::project_to_rotation(x.R_W_I * so3::exp(dx.template segment<3>(kTheta)));
  out.b_g += dx.template segment<3>(kBg);
  out.b_a += dx.template segment<3>(kBa);
  if constexpr (K > 0) out.e += dx.template tail<6 * K>();
  return out;
}

template <int K>
auto BasicImuNavigation<K>::boxminus(const State& a, const State& b) -> VectorN {
  VectorN dx;
  dx.template segment<3>(kP) = a.p_W - b.p_W;
  dx.template segment<3>(kV) = a.v_W - b.v_W;
  dx.template segment<3>(kTheta) = so3::log(b.R_W_I.transpose() * a.R_W_I);
  dx.template segment<3>(kBg) = a.b_g - b.b_g;
  dx.template segment<3>(kBa) = a.b_a - b.b_a;
  if constexpr (K > 0) dx.template tail<6 * K>() = a.e - b.e;
  return dx;
}

template class BasicImuNavigation<0>;
template class BasicImuNavigation<2>;

}  // namespace camstick::fusion
