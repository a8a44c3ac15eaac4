#pragma once
/// What a live filter must refuse before it uses a controller sample, and the counts
/// of everything refused, by reason (nothing is dropped silently). Content checks:
/// the source's invalid flag, the device number, NaN or infinity anywhere, a rotation
/// block that is not a rotation (what a non-unit quaternion becomes), a covariance that
/// is not symmetric positive definite. Order checks: a stamp equal to the device's
/// previous one (repeated) or earlier than the newest accepted stamp (out of order).
/// The filters add the gated outliers.
#include <array>
#include <map>
#include <optional>
#include <string>

#include "core/stream/pose_sample.h"

namespace camstick::fusion {

enum class Rejection {
  kFlaggedInvalid,     ///< the source marked the sample invalid
  kUnknownDevice,      ///< device not 1 or 2
  kNonFinite,          ///< NaN or infinity in the stamp, pose or covariance
  kInvalidRotation,    ///< rotation block not orthonormal with det +1 (|R^T R - I| > 1e-6)
  kBadCovariance,      ///< covariance not symmetric positive definite
  kRepeatedTimestamp,  ///< same stamp as the device's previous sample
  kOutOfOrder,         ///< earlier than the newest sample already used
  kOutlier,            ///< gated by the filter (chi-square test of the innovation)
  /// (Re-)initialising or resuming after a timeout from this sample needs the other
  /// controller's camera pose agreeing with it within the agreement window; it did not.
  kUnconfirmed,
  /// Farther from the same controller's previous sample than the stick can move in the
  /// time between them (FusionOptions::max_speed_m_s, max_angular_speed_rad_s) plus both
  /// samples' noise allow: the tracker jumped.
  kDiscontinuous,
};
constexpr int kRejectionCount = 10;

/// Snake-case name of a reason, as in reports ("out_of_order").
const char* to_string(Rejection reason);

/// The content checks (no order); nullopt when the sample is usable.
std::optional<Rejection> check_content(const PoseSample& sample);

/// Whether a sample moves its stream's clock: one that passes the content check. A
/// refused sample carries no time (its stamp may be as broken as its pose): it answers no
/// query stamped before it, is no tracking stamp, and moves no order check. Offline
/// fusion, the smoother and the live node all treat it so, and so give the answers of
/// the stream without it.
inline bool carries_time(const PoseSample& sample) { return !check_content(sample); }

struct FusionCounters {
  long received = 0;           ///< samples pushed
  long accepted = 0;           ///< used by the filter (including the initialising ones)
  long not_used = 0;           ///< valid but not for this filter (the other controller of a baseline)
  long reinitializations = 0;  ///< filter restarts after reinitialize_after_s of outliers
  long divergences = 0;        ///< filter restarts after its covariance broke down
  /// Measurements of a filter without its own gate that the driver's gate checked.
  long driver_gated_checks = 0;
  /// Per controller (index device - 1): samples pushed, and used by the filter.
  std::array<long, 2> received_by_device{}, accepted_by_device{};
  std::array<long, kRejectionCount> rejected{};

  long total_rejected() const;
  /// Every reason with its count (zeros included), by name.
  std::map<std::string, long> rejected_by_reason() const;
  void count(Rejection reason) { ++rejected[static_cast<int>(reason)]; }
  long operator[](Rejection reason) const { return rejected[static_cast<int>(reason)]; }
};

/// The order checks of a stream, sample by sample.
class OrderCheck {
 public:
  /// nullopt when `t_s` of `device` may follow what came before; then it is recorded.
  std::optional<Rejection> admit(double t_s, int device);
  /// Samples stamped before t_s are out of order from now on (a query was answered at t_s).
  void advance(double t_s) {
    if (t_s > newest_s_) newest_s_ = t_s;
  }
  /// Newest stamp admitted (s); -infinity before the first.
  double newest_s() const { return newest_s_; }

 private:
  double newest_s_ = -1e300;
  std::array<double, 2> last_s_{-1e300, -1e300};
};

}  // namespace camstick::fusion
