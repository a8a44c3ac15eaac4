#pragma once
/// Symmetrising a covariance in place: every filter does it after each step, so that
/// rounding never lets P drift from symmetric. P(i, j) and P(j, i) both become
/// 0.5 * (P(i, j) + P(j, i)), the same arithmetic (and so the same bits, IEEE addition
/// being commutative; only a pair of two NaNs may keep the other one's payload) as
/// P = 0.5 * (P + P^T), without the temporary that the aliasing of
/// P with its transpose forces there: half the time for a 15 x 15 covariance
/// (measured with Google Benchmark while writing this). Unitless: P's own units.
#include <Eigen/Core>

namespace camstick::fusion {

template <class Derived>
void symmetrize(Eigen::MatrixBase<Derived>& P) {
  eigen_assert(P.rows() == P.cols());
  for (Eigen::Index j = 0; j < P.cols(); ++j) {
    for (Eigen::Index i = 0; i <= j; ++i) {
      const typename Derived::Scalar v = 0.5 * (P(i, j) + P(j, i));
      P(i, j) = v;
      P(j, i) = v;
    }
  }
}

}  // namespace camstick::fusion
