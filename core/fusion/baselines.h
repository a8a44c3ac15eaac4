#pragma once
/// The baselines of the fusion experiments, behind the same PoseFilter interface:
/// - "controller1" / "controller2": the camera pose from one controller alone,
///   T_W_Hi * X_i of its newest sample (held until the next; the other is not used);
/// - "average": the per-sample average of the two camera poses (mean translation,
///   rotation midpoint by slerp) of the newest sample of each controller when their
///   stamps are at most average_max_skew_s apart, else the newest alone.
/// Neither predicts: an estimate asked for a later time is the held measurement. The
/// covariance is the measurement's (one controller) or (C1 + C2) / 4 (the average).
#include <array>
#include <optional>

#include "core/fusion/filter.h"
#include "core/fusion/options.h"

namespace camstick::fusion {

class SingleControllerFilter : public CopyablePoseFilter<SingleControllerFilter> {
 public:
  explicit SingleControllerFilter(int device) : device_(device) {}
  std::string name() const override { return device_ == 1 ? "controller1" : "controller2"; }
  bool initialized() const override { return last_.has_value(); }
  double time_s() const override { return t_s_; }
  void predict(double t_s) override {
    if (last_ && t_s > t_s_) t_s_ = t_s;
  }
  UpdateOutcome update(const CameraMeasurement& z) override;
  CameraEstimate estimate(double t_s) const override;
  void reset() override { last_.reset(); }

 private:
  int device_;
  double t_s_ = 0.0;
  std::optional<CameraMeasurement> last_;
};

class AverageFilter : public CopyablePoseFilter<AverageFilter> {
 public:
  explicit AverageFilter(const FusionOptions& options) : max_skew_s_(options.average_max_skew_s) {}
  std::string name() const override { return "average"; }
  bool initialized() const override { return last_[0].has_value() || last_[1].has_value(); }
  double time_s() const override { return t_s_; }
  void predict(double t_s) override {
    if (initialized() && t_s > t_s_) t_s_ = t_s;
  }
  UpdateOutcome update(const CameraMeasurement& z) override;
  CameraEstimate estimate(double t_s) const override;
  void reset() override { last_ = {}; }

 private:
  double max_skew_s_;
  double t_s_ = 0.0;
  std::array<std::optional<CameraMeasurement>, 2> last_;
};

}  // namespace camstick::fusion
