#pragma once
/// The cost functors of the recording refinement (recording_refinement.h), templated for
/// Ceres' automatic differentiation. Parameter blocks: poses as ceres_pose.h's PoseBlock
/// [t; q_xyzw] (camera poses T_W_C at the exposures, X_k = T_Hk_C, T_W_B), the time offset
/// d (1, s) and gyro biases (3, rad/s). Every residual is whitened: its covariance is I.
///
/// Included by recording_refinement.cpp only (it pulls in Ceres).
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "core/handeye/ceres_pose.h"

namespace camstick::handeye::residuals {

/// The residual array as an Eigen vector.
template <int N, typename T>
Eigen::Map<Eigen::Matrix<T, N, 1>> vector_at(T* residual) {
  return Eigen::Map<Eigen::Matrix<T, N, 1>>(residual);
}

template <typename T>
struct PoseOf {
  Eigen::Matrix<T, 3, 1> t;
  Eigen::Quaternion<T> q;
};

template <typename T>
PoseOf<T> pose_of(const T* block) {
  return {Eigen::Map<const Eigen::Matrix<T, 3, 1>>(block), Eigen::Map<const Eigen::Quaternion<T>>(block + 3)};
}

inline PoseOf<double> pose_of(const Pose& T) { return {T.translation(), Eigen::Quaterniond(T.linear()).normalized()}; }

template <typename T>
PoseOf<T> cast(const PoseOf<double>& p) {
  return {p.t.template cast<T>(), p.q.template cast<T>()};
}

template <typename T>
PoseOf<T> compose(const PoseOf<T>& a, const PoseOf<T>& b) {
  return {a.q * b.t + a.t, a.q * b.q};
}

template <typename T>
PoseOf<T> inverse(const PoseOf<T>& a) {
  const Eigen::Quaternion<T> q = a.q.conjugate();
  return {-(q * a.t), q};
}

template <typename T>
Eigen::Matrix<T, 6, 1> small(const PoseOf<T>& p) {
  return small_pose_vector<T>(p.t, p.q);
}

/// The tracker's body-frame error e of a controller measured at T_W_H: the measurement
/// against the model T_W_C X^-1, e = small(X T_W_C^-1 T_W_H).
template <typename T>
Eigen::Matrix<T, 6, 1> controller_error(const PoseOf<double>& T_W_H, const T* camera, const T* X) {
  return small(compose(compose(pose_of(X), inverse(pose_of(camera))), cast<T>(T_W_H)));
}

/// The first (or a white) tracker error of a chain: r = W e.
struct ControllerFirst {
  PoseOf<double> T_W_H;  ///< measured, interpolated to the image stamp
  Vector6d whitening;    ///< 1 / sigma per axis

  template <typename T>
  bool operator()(const T* camera, const T* X, T* residual) const {
    vector_at<6>(residual) = whitening.cast<T>().cwiseProduct(controller_error(T_W_H, camera, X));
    return true;
  }
};

/// The Gauss-Markov innovation between consecutive images a, b of one controller:
/// r = W (e_b - phi e_a), W = 1 / (sigma sqrt(1 - phi^2)) per axis.
struct ControllerInnovation {
  PoseOf<double> T_W_H_a, T_W_H_b;
  double phi;
  Vector6d whitening;

  template <typename T>
  bool operator()(const T* camera_a, const T* camera_b, const T* X, T* residual) const {
    const Eigen::Matrix<T, 6, 1> e_a = controller_error(T_W_H_a, camera_a, X);
    const Eigen::Matrix<T, 6, 1> e_b = controller_error(T_W_H_b, camera_b, X);
    vector_at<6>(residual) = whitening.cast<T>().cwiseProduct(e_b - T(phi) * e_a);
    return true;
  }
};

/// The camera pose d earlier than pose i, to first order in d: its position moved back
/// along the world velocity between the poses a and b around i, (t_b - t_a) / (t_b - t_a's
/// time span), its rotation back by d times the body rate (2 vec(q_a^-1 q_b) / span in a,
/// turned into i's frame). The motion within d, tens of ms, is smooth.
template <typename T>
PoseOf<T> moved_back(const PoseOf<T>& T_i, const PoseOf<T>& T_a, const PoseOf<T>& T_b, double span_s, const T& d) {
  const Eigen::Matrix<T, 3, 1> v_W = (T_b.t - T_a.t) / T(span_s);
  const Eigen::Quaternion<T> q_a_b = T_a.q.conjugate() * T_b.q;
  const T sign = q_a_b.w() < T(0) ? T(-2) : T(2);
  const Eigen::Matrix<T, 3, 1> omega_a = sign * q_a_b.vec() / T(span_s);
  const Eigen::Matrix<T, 3, 1> rotation = -d * ((T_i.q.conjugate() * T_a.q) * omega_a);
  T q[4];  // w, x, y, z
  ceres::AngleAxisToQuaternion(rotation.data(), q);
  return {T_i.t - d * v_W, T_i.q * Eigen::Quaternion<T>(q[0], q[1], q[2], q[3])};
}

/// A target observation, exposed at t_i - d: r = W small(T_W_B^-1 T_W_C(t_i - d) T_C_B),
/// W = L^-1 of its covariance, the camera at the exposure moved back from pose i along the
/// velocity between its neighbours a < i < b (moved_back).
struct TargetObservation {
  PoseOf<double> T_C_B;
  Matrix6d whitening;
  double span_s;  ///< t_b - t_a (s)

  template <typename T>
  Eigen::Matrix<T, 6, 1> error(const PoseOf<T>& T_W_C, const T* W_B) const {
    return small(compose(compose(inverse(pose_of(W_B)), T_W_C), cast<T>(T_C_B)));
  }
  template <typename T>
  bool operator()(const T* camera_a, const T* camera, const T* camera_b, const T* W_B, const T* d, T* residual) const {
    const PoseOf<T> T_i = pose_of(camera);
    vector_at<6>(residual) =
        whitening.cast<T>() * error(moved_back(T_i, pose_of(camera_a), pose_of(camera_b), span_s, d[0]), W_B);
    return true;
  }
};

/// The same where pose i is the first (a = i) or the last (b = i) of the two poses the
/// velocity comes from.
struct TargetObservationAtEnd {
  TargetObservation body;
  bool i_is_a;

  template <typename T>
  bool operator()(const T* camera_a, const T* camera_b, const T* W_B, const T* d, T* residual) const {
    const PoseOf<T> T_a = pose_of(camera_a), T_b = pose_of(camera_b);
    const PoseOf<T> moved = moved_back(i_is_a ? T_a : T_b, T_a, T_b, body.span_s, d[0]);
    vector_at<6>(residual) = body.whitening.cast<T>() * body.error(moved, W_B);
    return true;
  }
};

/// The same without motion (an image with no pose close enough on either side): the
/// time offset does not enter.
struct TargetObservationStill {
  TargetObservation body;
  template <typename T>
  bool operator()(const T* camera, const T* W_B, T* residual) const {
    vector_at<6>(residual) = body.whitening.cast<T>() * body.error(pose_of(camera), W_B);
    return true;
  }
};

/// A pose against its prior: r = W small(T_prior^-1 T).
struct PosePrior {
  PoseOf<double> prior;
  Matrix6d whitening;

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const Eigen::Matrix<T, 6, 1> e = small(compose(inverse(cast<T>(prior)), pose_of(pose)));
    vector_at<6>(residual) = whitening.cast<T>() * e;
    return true;
  }
};

/// A scalar against its prior: r = (x - mean) / sigma.
struct ScalarPrior {
  double mean, sigma;
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    residual[0] = (x[0] - T(mean)) / T(sigma);
    return true;
  }
};

/// The gyro's rotation between exposures a and b of the IMU frame I (R_W_I = R_W_C R_I_C^T):
/// r = W 2 vec((delta exp(J b))^-1 R_W_I,a^T R_W_I,b). `X` is X_k for a controller's IMU;
/// the camera's IMU (I = C) uses GyroIntervalCamera.
struct GyroIntervalController {
  Eigen::Quaterniond delta;
  Eigen::Matrix3d J_bias;
  double whitening;  ///< 1 / (noise density sqrt(duration))

  template <typename T>
  bool operator()(const T* camera_a, const T* camera_b, const T* X, const T* bias, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_a(camera_a + 3), q_b(camera_b + 3), q_I_C(X + 3);
    return evaluate<T>(q_a * q_I_C.conjugate(), q_b * q_I_C.conjugate(), bias, residual);
  }

  template <typename T>
  bool evaluate(const Eigen::Quaternion<T>& q_W_Ia, const Eigen::Quaternion<T>& q_W_Ib, const T* bias,
                T* residual) const {
    const Eigen::Matrix<T, 3, 1> correction = J_bias.cast<T>() * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(bias);
    T q_c[4];
    ceres::AngleAxisToQuaternion(correction.data(), q_c);
    const Eigen::Quaternion<T> measured = delta.cast<T>() * Eigen::Quaternion<T>(q_c[0], q_c[1], q_c[2], q_c[3]);
    const Eigen::Quaternion<T> q_err = measured.conjugate() * (q_W_Ia.conjugate() * q_W_Ib);
    const T sign = q_err.w() < T(0) ? T(-2) : T(2);
    vector_at<3>(residual) = T(whitening) * sign * q_err.vec();
    return true;
  }
};

struct GyroIntervalCamera {
  GyroIntervalController body;
  template <typename T>
  bool operator()(const T* camera_a, const T* camera_b, const T* bias, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_a(camera_a + 3), q_b(camera_b + 3);
    return body.evaluate<T>(Eigen::Quaternion<T>(q_a), Eigen::Quaternion<T>(q_b), bias, residual);
  }
};

/// The bias random walk between consecutive segments: r = (b_next - b) / (walk sqrt(L)).
struct BiasWalk {
  double whitening;
  template <typename T>
  bool operator()(const T* b, const T* b_next, T* residual) const {
    for (int i = 0; i < 3; ++i) residual[i] = T(whitening) * (b_next[i] - b[i]);
    return true;
  }
};

/// The first segment's bias against zero: r = b / sigma.
struct BiasPrior {
  double whitening;
  template <typename T>
  bool operator()(const T* b, T* residual) const {
    for (int i = 0; i < 3; ++i) residual[i] = T(whitening) * b[i];
    return true;
  }
};

}  // namespace camstick::handeye::residuals
