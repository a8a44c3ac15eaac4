#pragma once
/// Work that several experiments of one `camstick reproduce` run share: the simulated
/// datasets of the default scenarios they read unmodified (paper_square.yaml,
/// paper_handeye.yaml) and the hand-eye tables computed on them. Each is made once, by
/// the first experiment that asks, while the others that ask for the same key wait for
/// it; different keys are made concurrently. reproduce() creates one cache per run and
/// hands it to the experiments in ReproduceOptions::cache, so nothing outlives the run
/// (a later run with other options or --set overrides computes afresh). Everything in
/// it is a function of the scenario, the seed and the code, so sharing changes no result.
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "experiments/handeye_experiment.h"
#include "experiments/parallel.h"
#include "sim/simulator.h"

namespace camstick::experiments {

/// Values by key, each made once: get() returns the value that make() built for the
/// first caller of `key`; a make() that throws rethrows to every caller of that key.
template <class T>
class OnceMap {
 public:
  std::shared_ptr<const T> get(const std::string& key, const std::function<T()>& make) {
    std::promise<std::shared_ptr<const T>> promise;
    std::shared_future<std::shared_ptr<const T>> value;
    bool mine = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      const auto found = values_.find(key);
      if (found == values_.end()) {
        value = promise.get_future().share();
        values_.emplace(key, value);
        mine = true;
      } else {
        value = found->second;
      }
    }
    if (mine) {
      try {
        promise.set_value(std::make_shared<const T>(make()));
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    if (!mine) {
      const WaitingForOthers waiting;  // this thread's slot is free for other tasks meanwhile
      value.wait();
    }
    return value.get();
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_future<std::shared_ptr<const T>>> values_;
};

/// The shared work of one reproduce run (see the file comment).
class RunCache {
 public:
  /// Simulated datasets by "options|scenario file|index" (scenario_options_key), with
  /// their IMU streams.
  OnceMap<sim::SimulatedDataset> datasets;
  /// E2's hand-eye tables of paper_handeye.yaml by "options|dataset index".
  OnceMap<HandEyeTable> handeye_tables;
};

}  // namespace camstick::experiments
