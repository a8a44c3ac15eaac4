#include "core/fusion/rts_smoother.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <limits>
#include <type_traits>
#include <utility>

#include "core/errors.h"
#include "core/fusion/eskf.h"
#include "core/fusion/eskf_gm.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/smoother_pass.h"
#include "core/fusion/symmetrize.h"

namespace camstick::fusion {
namespace {

/// What the pose-only smoothable filters share: Eskf and EskfGm, each with its State,
/// covariance type and the pieces of its model (propagate, propagate_covariance,
/// process_noise, boxplus, boxminus, to_estimate).
template <class Filter>
using CovarianceOf = std::decay_t<decltype(std::declval<const Filter&>().covariance())>;

template <class Filter>
struct EskfNode {
  double t_s = 0.0;
  typename Filter::State x;
  CovarianceOf<Filter> P;
  bool segment_start = false;  ///< the filter was (re-)initialised here
  bool measured = false;       ///< a measurement was accepted at this stamp
};

/// The nodes of a pose-only filter: its state and covariance after each event, one node
/// per distinct stamp; the backward pass recomputes each step's prediction from the model.
/// (The interface: smoother_pass.h.)
template <class Filter>
class EskfNodes {
 public:
  using Node = EskfNode<Filter>;
  struct Memory {};  ///< nothing carries from one node to the next: a node is the filter's state

  EskfNodes(Filter&, size_t reserve) { nodes_.reserve(reserve); }
  void record(const Filter& filter, bool measured, bool segment_start) {
    if (!filter.initialized()) return;
    if (!nodes_.empty() && nodes_.back().t_s == filter.time_s() && !segment_start) {
      Node& n = nodes_.back();
      n.x = filter.state();
      n.P = filter.covariance();
      n.measured = n.measured || measured;
      return;
    }
    nodes_.push_back({filter.time_s(), filter.state(), filter.covariance(), segment_start, measured});
  }
  size_t size() const { return nodes_.size(); }
  double t_s(size_t k) const { return nodes_[k].t_s; }
  bool measured(size_t k) const { return nodes_[k].measured; }
  CameraEstimate estimate(size_t k, double t_s) const { return Filter::to_estimate(t_s, nodes_[k].x, nodes_[k].P); }
  void smooth_backward(const Filter& model);

  const Node& front() const { return nodes_.front(); }
  void append(const Node& n) { nodes_.push_back(n); }
  void keep_last() { nodes_.erase(nodes_.begin(), nodes_.end() - 1); }
  Memory memory() const { return {}; }
  void restart(const Memory&) { nodes_.clear(); }
  size_t bytes() const { return nodes_.capacity() * sizeof(Node); }

 private:
  std::vector<Node> nodes_;
};

// Eskf's process noise does not depend on the state; EskfGm's does (its errors' sigmas).
Eskf::Matrix15 process_noise_after(const Eskf& model, const Eskf::State&, double dt) { return model.process_noise(dt); }
EskfGm::MatrixN process_noise_after(const EskfGm& model, const EskfGm::State& x, double dt) {
  return model.process_noise(x, dt);
}

template <class Filter>
void EskfNodes<Filter>::smooth_backward(const Filter& model) {
  using Matrix = CovarianceOf<Filter>;
  std::vector<Node>& nodes = nodes_;
  for (size_t k = nodes.size() - 1; k-- > 0;) {
    const Node& next = nodes[k + 1];
    if (next.segment_start) continue;
    Node& n = nodes[k];
    const double dt = next.t_s - n.t_s;
    Matrix FP;
    const Matrix P_pred = model.propagate_covariance(n.x, n.P, dt, &FP) + process_noise_after(model, n.x, dt);
    // G = P F^T P_pred^-1, i.e. G^T = P_pred^-1 (F P).
    const Matrix G = Eigen::LLT<Matrix>(P_pred).solve(FP).transpose();
    const typename Filter::State x_pred = model.propagate(n.x, dt);
    // `next` already holds the smoothed successor.
    n.x = Filter::boxplus(n.x, G * Filter::boxminus(next.x, x_pred));
    n.P = n.P + G * (next.P - P_pred) * G.transpose();
    symmetrize(n.P);
  }
}

}  // namespace

template <class Filter>
FusionRun smooth_over(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                      const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                      const Pose& T_H2_C, const FusionOptions& options) {
  return smoother_pass::smooth<Filter, EskfNodes<Filter>>(stream, prepared, imu, query_times_s, T_H1_C, T_H2_C, options,
                                                          false);
}

template FusionRun smooth_over<Eskf>(const std::vector<PoseSample>&, const std::vector<PreparedSample>*,
                                     const std::vector<ImuSample>&, const std::vector<double>&, const Pose&,
                                     const Pose&, const FusionOptions&);
template FusionRun smooth_over<EskfGm>(const std::vector<PoseSample>&, const std::vector<PreparedSample>*,
                                       const std::vector<ImuSample>&, const std::vector<double>&, const Pose&,
                                       const Pose&, const FusionOptions&);

FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options) {
  return smooth_over<Eskf>(stream, nullptr, {}, query_times_s, T_H1_C, T_H2_C, options);
}

FusionRun smooth(const PreparedStream& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options) {
  stream.require_made_for(T_H1_C, T_H2_C, options);
  return smooth_over<Eskf>(stream.stream(), &stream.samples(), {}, query_times_s, T_H1_C, T_H2_C, options);
}

std::vector<std::string> smoothable_filters() {
  std::vector<std::string> names;
  for (const FilterDescriptor& d : filter_descriptors()) {
    if (d.smoother) names.push_back(d.name);
  }
  return names;
}

namespace {

Smoother smoother_of(const std::string& filter_name) {
  const FilterDescriptor& filter = filter_descriptor(filter_name);  // InputError: unknown filter
  if (!filter.smoother) {
    throw InputError(fmt::format("the smoother runs over {}; it cannot smooth '{}'",
                                 fmt::join(smoothable_filters(), " or "), filter_name));
  }
  return filter.smoother;
}

}  // namespace

FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<ImuSample>& imu,
                 const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
                 const FusionOptions& options, const std::string& filter_name) {
  FusionRun run = smoother_of(filter_name)(stream, nullptr, imu, query_times_s, T_H1_C, T_H2_C, options);
  run.filter = smoother_name(filter_name);
  return run;
}

std::string smoother_name(const std::string& filter_name) { return kSmootherPrefix + filter_name; }

Estimator Estimator::parse(const std::string& name) {
  const size_t prefix = std::string(kSmootherPrefix).size();
  if (name.rfind(kSmootherPrefix, 0) == 0) return {name.substr(prefix), true};
  return {name, false};
}

std::string Estimator::name() const { return smoothed ? smoother_name(filter) : filter; }

}  // namespace camstick::fusion
