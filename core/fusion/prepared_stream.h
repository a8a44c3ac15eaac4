#pragma once
/// A pose stream prepared once for several offline runs over it (E4 runs a dozen filters
/// over each dataset): the part of FilterDriver::push that depends on the stream, the
/// hand-eye transforms and the noise options alone, and not on the filter: the content
/// check, the camera measurement, and the continuity with the same controller's previous
/// sample that the stream's own order check admitted. A run given it takes the same
/// decisions, bit for bit, as one that computes them: a driver admits with its own order
/// check (query times move it), and where its previous admitted sample of the controller
/// is not the one the preparation assumed, it computes the continuity itself
/// (FilterDriver::push). Poses in m and rad, times in s.
#include <optional>
#include <vector>

#include "core/fusion/camera_measurement.h"
#include "core/fusion/options.h"
#include "core/fusion/sample_check.h"

namespace camstick::fusion {

/// What push() computes of one sample from the stream alone.
struct PreparedSample {
  std::optional<Rejection> content;  ///< check_content's verdict
  CameraMeasurement z;               ///< the camera measurement, when content passed
  long index = 0;                    ///< this sample's position in the stream
  /// Position of the previous sample of its controller that the stream's own order check
  /// admitted (-1: none), and whether this sample is continuous with it.
  long previous = -1;
  bool continuous = true;
};

/// sample_check.h's carries_time, read from `entry` when the sample has one (its content
/// check is done) and computed otherwise.
inline bool carries_time(const PoseSample& sample, const PreparedSample* entry) {
  return entry ? !entry->content : carries_time(sample);
}

class PreparedStream {
 public:
  /// `stream` (arrival order) must outlive this object unchanged; T_H1_C, T_H2_C as for
  /// fuse().
  PreparedStream(const std::vector<PoseSample>& stream, const Pose& T_H1_C, const Pose& T_H2_C,
                 const FusionOptions& options);
  /// A temporary stream would be gone before the runs.
  PreparedStream(std::vector<PoseSample>&& stream, const Pose& T_H1_C, const Pose& T_H2_C,
                 const FusionOptions& options) = delete;

  const std::vector<PoseSample>& stream() const { return stream_; }
  /// One per sample of stream(), in its order.
  const std::vector<PreparedSample>& samples() const { return samples_; }
  /// std::invalid_argument unless these are the transforms and options (noise, speed
  /// limits, gate) the stream was prepared with: other ones would need other decisions.
  void require_made_for(const Pose& T_H1_C, const Pose& T_H2_C, const FusionOptions& options) const;

 private:
  const std::vector<PoseSample>& stream_;
  Pose T_H_C_[2];
  FusionOptions options_;
  std::vector<PreparedSample> samples_;
};

}  // namespace camstick::fusion
