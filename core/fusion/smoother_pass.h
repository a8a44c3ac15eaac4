#pragma once
/// The part of the RTS smoother (rts_smoother.h) that does not depend on the filter: the
/// forward pass through the FilterDriver in the causal order (causal_order.h), one node
/// per distinct stamp, the backward pass over the nodes, and the answer at each query with
/// its validity. The smoother over the pose-only filters (rts_smoother.cpp) and the one
/// over the IMU-aided filters (imu_smoother.cpp) each give it their nodes:
///   Nodes(Filter&, size_t reserve)          hooks the filter, reserves the nodes
///   record(filter, measured, segment_start) after an event (one node per distinct stamp)
///   smooth_backward(filter)                 the backward pass (the filter is the model)
///   size(), t_s(k), measured(k), estimate(k, t_s)
///   Node, front(), append(node)             the first node; a node added after the last
///   keep_last()                             drops all nodes but the last
///   Memory, memory(), restart(memory)       what carries from one node to the next (IMU:
///                                           the transition since the last node); clears
///   bytes()                                 the nodes' memory (B)
/// Memory: the nodes of one segment of K distinct stamps at a time
/// (FusionOptions::smoother_segment_stamps). The forward pass keeps a checkpoint (the
/// filter, the driver, the nodes' memory, the place in the causal order) before the
/// event that makes the first node of each segment, and only the nodes since the last
/// checkpoint; then from the last segment to the first, the forward pass runs again from
/// the segment's checkpoint to the next (the same operations from the same state: the
/// same nodes, bit for bit) and the backward pass over it starts from the smoothed first
/// node of the segment after. Counters are those of the first forward pass. Times in s.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/errors.h"
#include "core/fusion/causal_order.h"
#include "core/fusion/filter_driver.h"
#include "core/fusion/plausibility.h"
#include "core/fusion/rts_smoother.h"

namespace camstick::fusion::smoother_pass {

/// The number of distinct stamps among the samples and the (sorted) query times: the
/// nodes a pass keeps, but for a second node at the stamp of a re-initialisation.
inline size_t distinct_stamps(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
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

/// Nodes per segment for `stamps` distinct stamps (FusionOptions::smoother_segment_stamps).
inline size_t segment_nodes(const FusionOptions& options, size_t stamps) {
  if (options.smoother_segment_stamps > 0) return static_cast<size_t>(options.smoother_segment_stamps);
  return std::max<size_t>(1, static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(stamps)))));
}

/// The smoother over `Filter` with nodes `Nodes`. `imu` goes to the filter through the
/// driver when its descriptor says it takes IMU samples; otherwise every one is counted as
/// received and not used, as fuse() does.
template <class Filter, class Nodes>
class Smoother {
 public:
  Smoother(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
           const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, const Pose& T_H1_C,
           const Pose& T_H2_C, const FusionOptions& options, bool uses_imu)
      : stream_(stream),
        prepared_(prepared),
        imu_(uses_imu ? imu : kNoImu),
        imu_received_(static_cast<long>(imu.size())),
        uses_imu_(uses_imu),
        queries_(query_times_s),
        options_(options),
        stamps_(distinct_stamps(stream, prepared, query_times_s)),
        segment_(segment_nodes(options, stamps_)),
        filter_(options),
        model_(T_H1_C, T_H2_C, options.controller_noise),
        driver_(std::in_place, filter_, model_, options),
        // One node per distinct stamp: reserving one per sample and query would claim three
        // times the memory for both controllers' samples sharing their stamps. A segment
        // holds one more: the smoothed node after it.
        nodes_(filter_, stamps_ <= segment_ ? stamps_ : segment_ + 1),
        query_node_(query_times_s.size(), -1) {}

  FusionRun run() {
    forward();
    FusionRun run;
    run.filter = smoother_name(filter_.name());
    run.counters = driver_->counters();
    run.imu_received = imu_received_;
    run.imu_not_used = uses_imu_ ? driver_->imu_not_used() : imu_received_;
    run.smoother_segments = static_cast<long>(checkpoints_.size());
    run.estimates.resize(queries_.size());
    for (size_t q = 0; q < queries_.size(); ++q) run.estimates[q].t_s = queries_[q];
    backward(run.estimates);
    // Capacities only grow: at the end they are the peak (with the one tentative checkpoint).
    run.smoother_peak_bytes = static_cast<long>(nodes_.bytes() + (checkpoints_.capacity() + 1) * sizeof(Checkpoint) +
                                                scratch_.capacity() * sizeof(double));
    return run;
  }

 private:
  /// The forward pass as it stood before the event that made node `node`.
  struct Checkpoint {
    CausalPosition position;
    size_t node;
    Filter filter;
    FilterDriver driver;
    typename Nodes::Memory memory;
    /// The stamp of the last accepted measurement before node `node` (-infinity: none).
    double measured_before;
  };

  void forward() {
    checkpoints_.reserve(stamps_ / segment_ + 2);
    checkpoints_.push_back(snapshot({}));
    checkpoints_.back().measured_before = -std::numeric_limits<double>::infinity();
    std::optional<Checkpoint> tentative;
    CausalWalk walk(stream_, prepared_, imu_, queries_);
    for (;;) {
      const CausalPosition at = walk.position();
      const CausalWalk::Step next = walk.next();
      if (next.event == CausalWalk::Event::kEnd) break;
      // The next segment is due: its checkpoint is the state before the event that makes
      // its first node (an IMU sample makes none).
      const bool due = made_ >= segment_ * checkpoints_.size();
      if (due && next.event != CausalWalk::Event::kImu) tentative.emplace(snapshot(at));
      const size_t made = made_;
      step(next);
      if (!due || made_ == made) continue;
      // The nodes before the new one are final (only the last node takes later events).
      double last = checkpoints_.back().measured_before;
      for (size_t k = 0; k + 1 < nodes_.size(); ++k) last = nodes_.measured(k) ? nodes_.t_s(k) : last;
      tentative->measured_before = last;
      checkpoints_.push_back(std::move(*tentative));
      tentative.reset();
      nodes_.keep_last();
    }
  }

  Checkpoint snapshot(const CausalPosition& at) const {
    return Checkpoint{at, made_, filter_, *driver_, nodes_.memory(), 0.0};
  }

  /// The forward pass again from checkpoint `from` up to position `to`.
  void rerun(const Checkpoint& from, const CausalPosition& to) {
    filter_ = from.filter;
    driver_.emplace(from.driver);
    nodes_.restart(from.memory);
    made_ = from.node;
    CausalWalk walk(stream_, prepared_, imu_, queries_, from.position);
    while (walk.position() != to) step(walk.next());
  }

  void step(const CausalWalk::Step& next) {
    switch (next.event) {
      case CausalWalk::Event::kSample: push(next.index); break;
      case CausalWalk::Event::kImu: driver_->push(imu_[next.index]); break;
      case CausalWalk::Event::kQuery: answer(next.index); break;
      case CausalWalk::Event::kEnd: break;
    }
  }

  void record(bool measured, bool segment_start) {
    const size_t size = nodes_.size();
    nodes_.record(filter_, measured, segment_start);
    made_ += nodes_.size() - size;
  }

  void push(size_t i) {
    const PushResult r = driver_->push(stream_[i], prepared_ ? &(*prepared_)[i] : nullptr);
    if (r.used() || r.rejection == Rejection::kOutlier) {
      const bool segment_start = r.reinitialized || r.outcome.status == UpdateOutcome::Status::kInitialized;
      record(!r.rejection, segment_start);
    }
  }

  /// The node that answers query q (none before the first measurement).
  void answer(size_t q) {
    if (!filter_.initialized()) return;
    driver_->advance(queries_[q]);
    record(false, false);
    query_node_[q] = static_cast<long>(made_) - 1;
  }

  /// From the last segment to the first: the nodes, the backward pass over them from the
  /// smoothed node after them, and the answers they give.
  void backward(std::vector<CameraEstimate>& estimates) {
    std::optional<typename Nodes::Node> successor;
    // Nearest accepted measurement after the segment, for validity.
    double after = std::numeric_limits<double>::infinity();
    size_t answered_from = queries_.size();  // the queries of the segments after this one
    for (size_t j = checkpoints_.size(); j-- > 0;) {
      const Checkpoint& c = checkpoints_[j];
      if (j + 1 < checkpoints_.size()) rerun(c, checkpoints_[j + 1].position);
      const size_t n = nodes_.size();
      if (successor) nodes_.append(*successor);
      if (nodes_.size() > 0) nodes_.smooth_backward(filter_);  // nothing accepted: every query stays invalid

      // Nearest accepted measurement before and after each node, for validity.
      scratch_.resize(2 * n);
      double* before_k = scratch_.data();
      double* after_k = scratch_.data() + n;
      double last = c.measured_before;
      for (size_t k = 0; k < n; ++k) before_k[k] = last = nodes_.measured(k) ? nodes_.t_s(k) : last;
      last = after;
      for (size_t k = n; k-- > 0;) after_k[k] = last = nodes_.measured(k) ? nodes_.t_s(k) : last;
      after = last;

      // The queries this segment's nodes answer; those the filter could not answer (-1,
      // not initialised) keep the estimate "not initialised".
      for (; answered_from > 0; --answered_from) {
        const size_t q = answered_from - 1;
        if (query_node_[q] < 0) continue;
        if (query_node_[q] < static_cast<long>(c.node)) break;
        const size_t k = static_cast<size_t>(query_node_[q]) - c.node;
        CameraEstimate& e = estimates[q];
        e = nodes_.estimate(k, queries_[q]);
        const double gap = std::min(e.t_s - before_k[k], after_k[k] - e.t_s);
        if (!(gap <= options_.timeout_s)) {
          e.valid = false;
          e.status = CameraEstimate::Status::kTimedOut;
        }
        apply_validity_bounds(e, options_);
      }
      if (n > 0) successor = nodes_.front();
    }
  }

  static inline const std::vector<ImuSample> kNoImu;

  const std::vector<PoseSample>& stream_;
  const std::vector<PreparedSample>* prepared_;
  const std::vector<ImuSample>& imu_;
  long imu_received_;
  bool uses_imu_;
  const std::vector<double>& queries_;
  const FusionOptions& options_;
  size_t stamps_;   ///< distinct stamps
  size_t segment_;  ///< nodes per segment
  Filter filter_;
  CameraMeasurementModel model_;
  std::optional<FilterDriver> driver_;  ///< re-made from a checkpoint's copy (it holds references)
  Nodes nodes_;
  size_t made_ = 0;               ///< nodes made so far: the index of the next
  std::vector<long> query_node_;  ///< node answering each query, or -1
  std::vector<Checkpoint> checkpoints_;
  std::vector<double> scratch_;  ///< a segment's nearest accepted measurements before and after its nodes
};

template <class Filter, class Nodes>
FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                 const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options, bool uses_imu) {
  if (!std::is_sorted(query_times_s.begin(), query_times_s.end())) {
    throw InputError("smoother: query times must not decrease");
  }
  return Smoother<Filter, Nodes>(stream, prepared, imu, query_times_s, T_H1_C, T_H2_C, options, uses_imu).run();
}

}  // namespace camstick::fusion::smoother_pass
