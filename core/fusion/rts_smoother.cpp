#include "core/fusion/rts_smoother.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <limits>
#include <type_traits>
#include <utility>

#include "core/errors.h"
#include "core/fusion/causal_order.h"
#include "core/fusion/eskf.h"
#include "core/fusion/eskf_gm.h"
#include "core/fusion/filter_driver.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/plausibility.h"
#include "core/fusion/symmetrize.h"

namespace camstick::fusion {
namespace {

/// What the two smoothable filters share: Eskf and EskfGm, each with its State, covariance
/// type and the pieces of its model (propagate, propagate_covariance, process_noise,
/// boxplus, boxminus, to_estimate).
template <class Filter>
using CovarianceOf = std::decay_t<decltype(std::declval<const Filter&>().covariance())>;

template <class Filter>
struct Node {
  double t_s = 0.0;
  typename Filter::State x;
  CovarianceOf<Filter> P;
  bool segment_start = false;  ///< the filter was (re-)initialised here
  bool measured = false;       ///< a measurement was accepted at this stamp
};

/// Records the filter after each event, one node per distinct stamp.
template <class Filter>
class NodeRecorder {
 public:
  explicit NodeRecorder(std::vector<Node<Filter>>& nodes) : nodes_(nodes) {}
  void record(const Filter& filter, bool measured, bool segment_start) {
    if (!filter.initialized()) return;
    if (!nodes_.empty() && nodes_.back().t_s == filter.time_s() && !segment_start) {
      Node<Filter>& n = nodes_.back();
      n.x = filter.state();
      n.P = filter.covariance();
      n.measured = n.measured || measured;
      return;
    }
    nodes_.push_back({filter.time_s(), filter.state(), filter.covariance(), segment_start, measured});
  }

 private:
  std::vector<Node<Filter>>& nodes_;
};

// Eskf's process noise does not depend on the state; EskfGm's does (its errors' sigmas).
Eskf::Matrix15 process_noise_after(const Eskf& model, const Eskf::State&, double dt) { return model.process_noise(dt); }
EskfGm::MatrixN process_noise_after(const EskfGm& model, const EskfGm::State& x, double dt) {
  return model.process_noise(x, dt);
}

/// The number of distinct stamps among the samples and the (sorted) query times: the
/// nodes the recorder keeps, but for a second node at the stamp of a re-initialisation.
size_t distinct_stamps(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                       const std::vector<double>& query_times_s) {
  size_t count = 0;
  double last = std::numeric_limits<double>::quiet_NaN();
  const auto take = [&](double t_s) {
    if (!(t_s == last)) ++count;
    last = t_s;
  };
  visit_in_causal_order(
      stream, prepared, {}, query_times_s,
      [&](size_t i) {
        // A sample refused by the content check has no node.
        if (carries_time(stream[i], prepared ? &(*prepared)[i] : nullptr)) take(stream[i].t_s);
      },
      [](size_t) {}, [&](size_t q) { take(query_times_s[q]); });
  return count;
}

template <class Filter>
void smooth_backward(std::vector<Node<Filter>>& nodes, const Filter& model) {
  using Matrix = CovarianceOf<Filter>;
  for (size_t k = nodes.size() - 1; k-- > 0;) {
    const Node<Filter>& next = nodes[k + 1];
    if (next.segment_start) continue;
    Node<Filter>& n = nodes[k];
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
                      const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
                      const FusionOptions& options) {
  if (!std::is_sorted(query_times_s.begin(), query_times_s.end())) {
    throw InputError("smoother: query times must not decrease");
  }
  Filter filter(options);
  const CameraMeasurementModel model(T_H1_C, T_H2_C, options.controller_noise);
  FilterDriver driver(filter, model, options);
  std::vector<Node<Filter>> nodes;
  // One node per distinct stamp: reserving one per sample and query would claim three
  // times the memory (2 kB a node over eskf) for both controllers' samples sharing their stamps.
  nodes.reserve(distinct_stamps(stream, prepared, query_times_s));
  NodeRecorder<Filter> recorder(nodes);
  // Node index answering each query (or none before the first measurement).
  std::vector<long> query_node(query_times_s.size(), -1);
  const auto answer = [&](size_t q) {
    if (!filter.initialized()) return;
    driver.advance(query_times_s[q]);
    recorder.record(filter, false, false);
    query_node[q] = static_cast<long>(nodes.size()) - 1;
  };
  const auto push = [&](size_t i) {
    const PushResult r = driver.push(stream[i], prepared ? &(*prepared)[i] : nullptr);
    if (r.used() || r.rejection == Rejection::kOutlier) {
      const bool segment_start = r.reinitialized || r.outcome.status == UpdateOutcome::Status::kInitialized;
      recorder.record(filter, !r.rejection, segment_start);
    }
  };
  visit_in_causal_order(
      stream, prepared, {}, query_times_s, push, [](size_t) {}, answer);
  if (!nodes.empty()) smooth_backward(nodes, filter);  // nothing accepted: every query stays invalid

  // Nearest accepted measurement before and after each node, for validity.
  const size_t n = nodes.size();
  std::vector<double> before(n), after(n);
  double last = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < n; ++k) before[k] = last = nodes[k].measured ? nodes[k].t_s : last;
  last = std::numeric_limits<double>::infinity();
  for (size_t k = n; k-- > 0;) after[k] = last = nodes[k].measured ? nodes[k].t_s : last;

  FusionRun run;
  run.filter = smoother_name(filter.name());
  run.counters = driver.counters();
  run.estimates.reserve(query_times_s.size());
  for (size_t i = 0; i < query_times_s.size(); ++i) {
    CameraEstimate e;
    e.t_s = query_times_s[i];
    const long k = query_node[i];
    if (k >= 0) {
      e = Filter::to_estimate(query_times_s[i], nodes[k].x, nodes[k].P);
      const double gap = std::min(e.t_s - before[k], after[k] - e.t_s);
      if (!(gap <= options.timeout_s)) {
        e.valid = false;
        e.status = CameraEstimate::Status::kTimedOut;
      }
      apply_validity_bounds(e, options);
    }
    run.estimates.push_back(e);
  }
  return run;
}

template FusionRun smooth_over<Eskf>(const std::vector<PoseSample>&, const std::vector<PreparedSample>*,
                                     const std::vector<double>&, const Pose&, const Pose&, const FusionOptions&);
template FusionRun smooth_over<EskfGm>(const std::vector<PoseSample>&, const std::vector<PreparedSample>*,
                                       const std::vector<double>&, const Pose&, const Pose&, const FusionOptions&);

FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options) {
  return smooth_over<Eskf>(stream, nullptr, query_times_s, T_H1_C, T_H2_C, options);
}

FusionRun smooth(const PreparedStream& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options) {
  stream.require_made_for(T_H1_C, T_H2_C, options);
  return smooth_over<Eskf>(stream.stream(), &stream.samples(), query_times_s, T_H1_C, T_H2_C, options);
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
  FusionRun run = smoother_of(filter_name)(stream, nullptr, query_times_s, T_H1_C, T_H2_C, options);
  run.filter = smoother_name(filter_name);
  run.imu_received = run.imu_not_used = static_cast<long>(imu.size());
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
