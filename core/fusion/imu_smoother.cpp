// The RTS smoother over the IMU-aided filters imu-eskf and imu-eskf-gm (rts_smoother.h):
// the nodes keep, beside the filtered state, the transition of the IMU steps from the
// previous node and the filter's prediction at the node (imu_navigation.h Transition),
// so the backward pass runs over the chain the filter propagated, IMU sample by sample.
#include <Eigen/Cholesky>
#include <vector>

#include "core/fusion/error_state_blocks.h"
#include "core/fusion/imu_eskf.h"
#include "core/fusion/rts_smoother.h"
#include "core/fusion/smoother_pass.h"
#include "core/fusion/symmetrize.h"

namespace camstick::fusion {
namespace {

/// (The interface: smoother_pass.h.)
template <int K>
class ImuNodes {
 public:
  using Filter = BasicImuEskf<K>;
  using Navigation = BasicImuNavigation<K>;
  /// The transition since the last node, which the next node takes.
  using Memory = typename Navigation::Transition;
  struct Node {
    double t_s = 0.0;
    typename Navigation::State x;        ///< filtered, then smoothed
    typename Navigation::MatrixN P;      ///< its covariance
    typename Navigation::MatrixN Phi;    ///< error transition from the previous node to this one
    typename Navigation::State x_prior;  ///< the filter's prediction at this node, before its corrections
    typename Navigation::MatrixN P_prior;
    Pose T_I_C = Pose::Identity();  ///< the state's IMU to the camera
    bool segment_start = false;     ///< the filter was (re-)initialised here
    bool measured = false;          ///< a measurement was accepted at this stamp
  };

  ImuNodes(Filter& filter, size_t reserve) {
    filter.record_transitions(&transition_);
    nodes_.reserve(reserve);
  }
  ImuNodes(const ImuNodes&) = delete;  // the filter writes to transition_
  ImuNodes& operator=(const ImuNodes&) = delete;

  void record(const Filter& filter, bool measured, bool segment_start) {
    if (!filter.initialized()) return;
    const Navigation& nav = filter.navigation();
    if (!nodes_.empty() && nodes_.back().t_s == filter.time_s() && !segment_start) {
      Node& n = nodes_.back();
      n.x = nav.state();
      n.P = nav.covariance();
      n.measured = n.measured || measured;
      // A controller's first sample at this stamp restarted its error state after the
      // node's prior was taken: the chain restarts it before the node (the measurements at
      // one stamp then start from the restarted prior, which changes nothing else).
      for (int k = 0; k < K; ++k) {
        if (!transition_.restarted[k]) continue;
        const int e = Navigation::kE + 6 * k;
        restart_error_block(n.P_prior, e, transition_.restart_sigma[k]);
        n.x_prior.e.template segment<6>(6 * k).setZero();
        n.Phi.template middleRows<6>(e).setZero();
      }
      transition_.mark();
      return;
    }
    Node n;
    n.t_s = filter.time_s();
    n.x = nav.state();
    n.P = nav.covariance();
    n.Phi = transition_.Phi;
    n.x_prior = transition_.corrected ? transition_.x_prior : n.x;
    n.P_prior = transition_.corrected ? transition_.P_prior : n.P;
    n.T_I_C = filter.T_I_C();
    n.segment_start = segment_start;
    n.measured = measured;
    nodes_.push_back(std::move(n));
    transition_.mark();
  }

  size_t size() const { return nodes_.size(); }
  double t_s(size_t k) const { return nodes_[k].t_s; }
  bool measured(size_t k) const { return nodes_[k].measured; }

  CameraEstimate estimate(size_t k, double t_s) const {
    const Node& n = nodes_[k];
    Navigation nav;
    nav.restore(t_s, n.x, n.P);
    CameraEstimate e;
    e.t_s = t_s;
    e.T_W_C = nav.T_W_I() * n.T_I_C;
    e.covariance = nav.pose_covariance(n.T_I_C);
    e.valid = true;
    e.status = CameraEstimate::Status::kValid;
    return e;
  }

  const Node& front() const { return nodes_.front(); }
  void append(const Node& n) { nodes_.push_back(n); }
  void keep_last() { nodes_.erase(nodes_.begin(), nodes_.end() - 1); }
  const Memory& memory() const { return transition_; }
  void restart(const Memory& memory) {
    nodes_.clear();
    transition_ = memory;  // in place: the filter writes to it
  }
  size_t bytes() const { return nodes_.capacity() * sizeof(Node); }

  void smooth_backward(const Filter&) {
    using Matrix = typename Navigation::MatrixN;
    for (size_t k = nodes_.size() - 1; k-- > 0;) {
      const Node& next = nodes_[k + 1];
      if (next.segment_start) continue;
      Node& n = nodes_[k];
      // G = P Phi^T P_pred^-1, i.e. G^T = P_pred^-1 (Phi P).
      const Matrix PhiP = next.Phi * n.P;
      const Matrix G = Eigen::LLT<Matrix>(next.P_prior).solve(PhiP).transpose();
      // `next` already holds the smoothed successor.
      n.x = Navigation::boxplus(n.x, G * Navigation::boxminus(next.x, next.x_prior));
      n.P = n.P + G * (next.P - next.P_prior) * G.transpose();
      symmetrize(n.P);
    }
  }

 private:
  std::vector<Node> nodes_;
  typename Navigation::Transition transition_;
};

}  // namespace

template <>
FusionRun smooth_over<ImuEskf>(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                               const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s,
                               const Pose& T_H1_C, const Pose& T_H2_C, const FusionOptions& options) {
  return smoother_pass::smooth<ImuEskf, ImuNodes<0>>(stream, prepared, imu, query_times_s, T_H1_C, T_H2_C, options,
                                                     true);
}

template <>
FusionRun smooth_over<ImuEskfGm>(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                                 const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s,
                                 const Pose& T_H1_C, const Pose& T_H2_C, const FusionOptions& options) {
  return smoother_pass::smooth<ImuEskfGm, ImuNodes<2>>(stream, prepared, imu, query_times_s, T_H1_C, T_H2_C, options,
                                                       true);
}

}  // namespace camstick::fusion
