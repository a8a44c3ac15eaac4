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

/// True when a query stamped query_t_s is answered before an event (a pose sample that
/// carries time, or an IMU sample) stamped event_t_s: the query sees only what came up to
/// its own stamp.
inline bool query_goes_before(double query_t_s, double event_t_s) { return query_t_s < event_t_s; }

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
    for (; next_ < t_s_.size() && query_goes_before(t_s_[next_], t_s); ++next_) answer(first_ + next_);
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

/// A place in the causal order of whole inputs (those of visit_in_causal_order): the
/// pose sample, IMU sample and query to be visited next, by index.
struct CausalPosition {
  std::size_t sample = 0, imu = 0, query = 0;
  bool operator==(const CausalPosition& o) const { return sample == o.sample && imu == o.imu && query == o.query; }
  bool operator!=(const CausalPosition& o) const { return !(*this == o); }
};

/// The rule over whole inputs, one event at a time, from the start or from a position a
/// walk over the same inputs reached (the smoother resumes its forward pass from its
/// checkpoints, rts_smoother.h): the events after a position are those a walk from the
/// start visits after it. The inputs must outlive the walk. Polls the stop flag
/// (core/system/interrupt.h) every 1024 pose samples.
class CausalWalk {
 public:
  enum class Event { kSample, kImu, kQuery, kEnd };
  struct Step {
    Event event;
    std::size_t index;  ///< in the event's input
  };

  /// `prepared`: one PreparedStream entry per sample of `stream`, or null.
  CausalWalk(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
             const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, CausalPosition from = {})
      : stream_(stream), prepared_(prepared), imu_(imu), queries_(query_times_s), at_(from) {}

  /// The next event; kEnd once every event was visited.
  Step next() {
    double before = std::numeric_limits<double>::infinity();  // the pending pose sample's stamp
    if (at_.sample < stream_.size()) {
      if (!sample_carries_time()) return {Event::kSample, at_.sample++};
      before = stream_[at_.sample].t_s;
    }
    // IMU samples up to the pose sample's stamp (all at the end), each after the queries
    // stamped before it; then the queries stamped before the pose sample (all at the end).
    if (at_.imu < imu_.size() && imu_goes_before(imu_[at_.imu].t_s, before)) {
      if (query_before(imu_[at_.imu].t_s)) return {Event::kQuery, at_.query++};
      return {Event::kImu, at_.imu++};
    }
    if (query_before(before)) return {Event::kQuery, at_.query++};
    if (at_.sample < stream_.size()) return {Event::kSample, at_.sample++};
    return {Event::kEnd, 0};
  }
  /// The position of the next event.
  const CausalPosition& position() const { return at_; }

 private:
  bool query_before(double t_s) const {
    return at_.query < queries_.size() && query_goes_before(queries_[at_.query], t_s);
  }
  bool sample_carries_time() {
    if (timed_sample_ != at_.sample) {
      if ((at_.sample + 1) % 1024 == 0) {
        system::throw_if_interrupted();
        system::report_progress(static_cast<double>(at_.sample + 1) / static_cast<double>(stream_.size()));
      }
      timed_sample_ = at_.sample;
      timed_ = carries_time(stream_[at_.sample], prepared_ ? &(*prepared_)[at_.sample] : nullptr);
    }
    return timed_;
  }

  const std::vector<PoseSample>& stream_;
  const std::vector<PreparedSample>* prepared_;
  const std::vector<ImuSample>& imu_;
  const std::vector<double>& queries_;
  CausalPosition at_;
  std::size_t timed_sample_ = static_cast<std::size_t>(-1);  ///< the sample timed_ is for
  bool timed_ = false;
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
  CausalWalk walk(stream, prepared, imu, query_times_s);
  for (;;) {
    const CausalWalk::Step step = walk.next();
    switch (step.event) {
      case CausalWalk::Event::kSample: on_sample(step.index); break;
      case CausalWalk::Event::kImu: on_imu(step.index); break;
      case CausalWalk::Event::kQuery: on_query(step.index); break;
      case CausalWalk::Event::kEnd: return;
    }
  }
}

}  // namespace camstick::fusion
