#include "core/fusion/rl_ukf.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <stdexcept>

#include "core/fusion/symmetrize.h"
#include "core/fusion/ukf_state.h"

namespace camstick::fusion {
namespace {

/// The unscented correction of a measurement that stacks M / 6 observations of the
/// first six state components, robot_localization's way: Pzz and Pxz from the given
/// sigma points (centred on the current mean x), gain K = Pxz (Pzz + R)^-1, and the
/// covariance update P -= K Pzz K^T, without R. Returns the squared Mahalanobis distance
/// of the innovation, or a negative value when Pzz + R is not positive definite.
template <int M>
double correct_stacked(const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, M>& R,
                       const PaperUkf::SigmaPoints& X, const Eigen::Matrix<double, PaperUkf::kSigma, 1>& wm,
                       const Eigen::Matrix<double, PaperUkf::kSigma, 1>& wc, PaperUkf::Vector15& x,
                       PaperUkf::Matrix15& P) {
  constexpr int kSigma = PaperUkf::kSigma;
  Eigen::Matrix<double, M, kSigma> Z;
  for (int block = 0; block < M / 6; ++block) Z.template middleRows<6>(6 * block) = X.template topRows<6>();
  const Eigen::Matrix<double, M, 1> z_mean = Z * wm;
  const Eigen::Matrix<double, M, kSigma> DZ = Z.colwise() - z_mean;
  const PaperUkf::SigmaPoints DX = X.colwise() - x;
  const Eigen::Matrix<double, M, M> Pzz = DZ * wc.asDiagonal() * DZ.transpose();
  const Eigen::Matrix<double, PaperUkf::kN, M> Pxz = DX * wc.asDiagonal() * DZ.transpose();
  const Eigen::Matrix<double, M, M> S = Pzz + R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success) return -1.0;
  const Eigen::Matrix<double, PaperUkf::kN, M> K = llt.solve(Pxz.transpose()).transpose();
  const Eigen::Matrix<double, M, 1> innovation = z - z_mean;
  x += K * innovation;
  P -= K * Pzz * K.transpose();
  symmetrize(P);
  recover_real_part(x.template segment<3>(3));
  return innovation.dot(llt.solve(innovation));
}

}  // namespace

RlUkf::RlUkf(const FusionOptions& options)
    : options_(options), model_(options), received_covariance_(controller_covariance(options.controller_noise)) {}

void RlUkf::predict(double t_s) {
  if (!initialized_) return;
  const double dt = t_s - t_s_;
  if (!(dt > 0.0)) return;
  SigmaPoints X;
  try {
    X = model_.sigma_points(x_, P_);
  } catch (const std::invalid_argument&) {
    initialized_ = false;  // diverged: start again from the next measurement
    return;
  }
  for (int i = 0; i < PaperUkf::kSigma; ++i) X.col(i) = PaperUkf::motion(X.col(i), dt);
  x_.noalias() = X * model_.mean_weights();
  const SigmaPoints D = X.colwise() - x_;
  P_.noalias() = D * model_.covariance_weights().asDiagonal() * D.transpose();
  P_.diagonal() += Eigen::Map<const Vector15>(options_.paper_ukf.process_noise_per_s.data()) * dt;
  symmetrize(P_);
  recover_real_part(x_.segment<3>(3));
  // The propagated points, as they are: they carry the motion but not this step's noise.
  X_ = X;
  sigma_points_from_predict_ = true;
  t_s_ = t_s;
}

UpdateOutcome RlUkf::update(const CameraMeasurement& z) {
  Matrix6d J;
  const Vector6d zv = PaperUkf::measurement_vector(z.T_W_C, &J);
  const Matrix6d Rz = J * received_covariance_ * J.transpose();
  if (!initialized_) {
    PaperUkf::initial_state(zv, Rz, options_.initial_sigma, x_, P_);
    t_s_ = z.t_s;
    initialized_ = true;
    sigma_points_from_predict_ = false;
    return {UpdateOutcome::Status::kInitialized, 0.0};
  }
  if (!sigma_points_from_predict_) {
    try {
      X_ = model_.sigma_points(x_, P_);
    } catch (const std::invalid_argument&) {
      initialized_ = false;
      return {UpdateOutcome::Status::kNotUsed, 0.0};
    }
  }
  const double d2 = correct_stacked<6>(zv, Rz, X_, model_.mean_weights(), model_.covariance_weights(), x_, P_);
  sigma_points_from_predict_ = false;
  if (d2 < 0.0) return {UpdateOutcome::Status::kNotUsed, 0.0};
  return {UpdateOutcome::Status::kAccepted, d2};
}

UpdateOutcome RlUkf::update_jointly(const std::vector<CameraMeasurement>& measurements) {
  if (!initialized_) throw std::logic_error("rl-ukf: update_jointly before initialisation");
  std::set<int> devices;
  for (const CameraMeasurement& m : measurements) devices.insert(m.device);
  if (measurements.size() != 2 || devices.size() != 2) {
    throw std::invalid_argument("rl-ukf: update_jointly takes one measurement of each controller");
  }
  Eigen::Matrix<double, 12, 1> z;
  Eigen::Matrix<double, 12, 12> R = Eigen::Matrix<double, 12, 12>::Zero();
  for (int i = 0; i < 2; ++i) {
    Matrix6d J;
    z.segment<6>(6 * i) = PaperUkf::measurement_vector(measurements[i].T_W_C, &J);
    R.block<6, 6>(6 * i, 6 * i) = J * received_covariance_ * J.transpose();
  }
  if (!sigma_points_from_predict_) X_ = model_.sigma_points(x_, P_);
  const double d2 = correct_stacked<12>(z, R, X_, model_.mean_weights(), model_.covariance_weights(), x_, P_);
  sigma_points_from_predict_ = false;
  if (d2 < 0.0) return {UpdateOutcome::Status::kNotUsed, 0.0};
  return {UpdateOutcome::Status::kAccepted, d2};
}

CameraEstimate RlUkf::estimate(double t_s) const {
  // At or before the state's time predict() changes nothing: no copy (the driver asks at
  // every sample's own stamp, after predicting to it).
  if (initialized_ && !(t_s - t_s_ > 0.0)) {
    return estimate_from_vector_part_state(t_s, x_.head<3>(), x_.segment<3>(3), P_.topLeftCorner<6, 6>());
  }
  RlUkf copy = *this;
  copy.predict(t_s);
  if (!copy.initialized_) {
    CameraEstimate diverged;
    diverged.t_s = t_s;
    return diverged;
  }
  return estimate_from_vector_part_state(t_s, copy.x_.head<3>(), copy.x_.segment<3>(3), copy.P_.topLeftCorner<6, 6>());
}

}  // namespace camstick::fusion
