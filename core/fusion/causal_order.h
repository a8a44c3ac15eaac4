#pragma once
/// The causal ordering rule, written once for every run that fuses samples as they come and
/// answers queries (image stamps, or times a caller asks for): offline `camstick fuse` and
/// the smoother's forward pass, the live core of both nodes (drivers/live/live_fusion.h) and
/// the HIL's player.
/// - A query stamped t is answered before the first event stamped after t, and after every
///   event stamped at or before t. An event is a pose sample that passes the content check
///   (it carries time, sample_check.h: a refused sample changes no answer) or an IMU sample.
/// - An IMU sample goes in before the first pose sample that carries a time at or after its
///   stamp (so a query at an IMU sample's stamp is answered after it).
/// The state that answers a query is then the one after every sample up to the query's
/// time, wherever the samples come from. Times in s.
#include <cstddef>
#include <limits>
#include <vector>

#include "core/fusion/prepared_stream.h"
#include "core/fusion/sample_check.h"
#include "core/stream/imu_sample.h"
#include "core/stream/pose_sample.h"
#include "core/system/interrupt.h"
#include "core/system/progress.h"

namespace camstick::fusion {

/// True when an IMU sample stamped imu_t_s goes in before a pose sample (that carries time)
/// stamped sample_t_s.
inline bool imu_goes_before(double imu_t_s, double sample_t_s) { return imu_t_s <= sample_t_s; }

/// The queries of one run, waiting in the order they were added until the rule says they
/// are due. Each is answered once, by its number: 0, 1, ... in the order added.
class CausalQueries {
 public:
  /// A query stamped t_s (s), not earlier than the previous one (the caller refuses others).
  void add(double t_s) { t_s_.push_back(t_s); }
  /// Before pose sample `sample` (with its PreparedStream entry, or null): answers the
  /// waiting queries it must not precede; a sample without time answers none.
  template <class Answer>
  void before_sample(const PoseSample& sample, const PreparedSample* entry, Answer&& answer) {
    if (carries_time(sample, entry)) answer_before(sample.t_s, answer);
  }
  /// Before an IMU sample stamped t_s.
  template <class Answer>
  void before_imu(double t_s, Answer&& answer) {
    answer_before(t_s, answer);
  }
  /// At the end of the inputs: every query still waiting.
  template <class Answer>
  void finish(Answer&& answer) {
    answer_before(std::numeric_limits<double>::infinity(), answer);
  }
  /// Queries added and not answered yet.
  std::size_t waiting() const { return t_s_.size() - next_; }

 private:
  template <class Answer>
  void answer_before(double t_s, Answer& answer) {
    for (; next_ < t_s_.size() && t_s_[next_] < t_s; ++next_) answer(first_ + next_);
    if (next_ == t_s_.size() && next_ > 0) {  // all answered: memory stays bounded on a live run
      first_ += next_;
      t_s_.clear();
      next_ = 0;
    }
  }

  std::vector<double> t_s_;  ///< the queries since the last time all were answered
  std::size_t next_ = 0;     ///< first waiting one in t_s_
  std::size_t first_ = 0;    ///< the number of t_s_[0]
};

/// The rule over whole inputs: calls on_sample(k) for each pose sample of `stream` (arrival
/// order), on_imu(i) for each sample of `imu` (time order) and on_query(q) for each of the
/// non-decreasing `query_times_s`, in the order the rule gives. `prepared`: one
/// PreparedStream entry per sample of `stream`, or null. Polls the stop flag
/// (core/system/interrupt.h) every 1024 samples.
template <class OnSample, class OnImu, class OnQuery>
void visit_in_causal_order(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                           const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s,
                           OnSample&& on_sample, OnImu&& on_imu, OnQuery&& on_query) {
  CausalQueries queries;
  for (const double t_s : query_times_s) queries.add(t_s);
  std::size_t next_imu = 0;
  const auto imu_until = [&](double t_s) {
    for (; next_imu < imu.size() && imu_goes_before(imu[next_imu].t_s, t_s); ++next_imu) {
      queries.before_imu(imu[next_imu].t_s, on_query);
      on_imu(next_imu);
    }
  };
  for (std::size_t k = 0; k < stream.size(); ++k) {
    if ((k + 1) % 1024 == 0) {
      system::throw_if_interrupted();
      system::report_progress(static_cast<double>(k + 1) / static_cast<double>(stream.size()));
    }
    const PreparedSample* entry = prepared ? &(*prepared)[k] : nullptr;
    if (carries_time(stream[k], entry)) imu_until(stream[k].t_s);
    queries.before_sample(stream[k], entry, on_query);
    on_sample(k);
  }
  imu_until(std::numeric_limits<double>::infinity());
  queries.finish(on_query);
}

}  // namespace camstick::fusion
