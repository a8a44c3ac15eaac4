#pragma once
/// Where a streaming import's samples go: each stream (a controller's poses, an IMU, the
/// image stamps) is put back into stamp order within a window (stamp_order_buffer.h) and
/// written line by line into the dataset's staging directory (core/io/stream_file_writer.h)
/// as samples leave the window, so that memory does not grow with the recording. A sample
/// stamped at or before the last one written of its stream cannot follow it in the file: it
/// is refused and counted ("stamp not after the previous").
///
/// Times: the dataset's t_s are seconds since a time origin (ns) fixed at the first write:
/// the origin a camstick export carried, else the whole second at or before the earliest
/// stamp seen until then (at least a window of the recording).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/geometry/types.h"
#include "core/io/stream_file_writer.h"
#include "drivers/ros2/stamp_order_buffer.h"

namespace camstick::ros2 {

class TimeOrigin {
 public:
  /// The origin a camstick export carried; InputError naming `where` when samples were
  /// written with another origin already (the carried dataset must come first).
  void set_carried(std::int64_t origin_ns, const std::string& where);
  /// A sample's stamp (ns), before the origin is fixed.
  void saw(std::int64_t stamp_ns);
  /// Fixes the origin (first call) and returns it.
  std::int64_t fix();
  bool fixed() const { return fixed_; }
  bool carried() const { return carried_; }
  std::int64_t ns() const { return origin_ns_; }  ///< the origin (once fixed)
  /// t_s of a stamp (s since the origin; fix() first).
  double t_s(std::int64_t stamp_ns) const { return static_cast<double>(stamp_ns - origin_ns_) * 1e-9; }

 private:
  std::optional<std::int64_t> earliest_;
  std::int64_t origin_ns_ = 0;
  bool fixed_ = false;
  bool carried_ = false;
};

/// One ordered stream into one file. `Sample` is what the stream holds (a Pose, an
/// ImuSample, an image file name); `write` turns (t_s, sample) into a line of the file
/// (opened lazily, by `open`, at the first sample written); `refuse` is told of a sample
/// that cannot be written (e.g. to delete its PNG).
template <typename Sample, typename Writer>
class OrderedSink {
 public:
  using Open = std::function<std::unique_ptr<Writer>()>;
  using Write = std::function<void(Writer&, double t_s, Sample&&)>;
  using Refuse = std::function<void(Sample&&)>;

  OrderedSink(std::int64_t window_ns, TimeOrigin& origin, Open open, Write write, Refuse refuse = {})
      : buffer_(window_ns),
        origin_(origin),
        open_(std::move(open)),
        write_(std::move(write)),
        refuse_(std::move(refuse)) {}

  void push(std::int64_t stamp_ns, Sample sample) {
    origin_.saw(stamp_ns);
    buffer_.push(stamp_ns, std::move(sample));
    buffer_.release([this](std::int64_t ns, Sample&& s) { take(ns, std::move(s)); });
  }
  /// Writes what is held (at the end of the recording) and closes the file.
  void finish() {
    buffer_.release([this](std::int64_t ns, Sample&& s) { take(ns, std::move(s)); }, true);
    if (writer_) writer_->close();
  }
  long written() const { return written_; }
  long refused() const { return refused_; }  ///< stamp not after the previous
  std::int64_t first_ns() const { return first_ns_; }
  std::int64_t last_ns() const { return last_ns_; }

 private:
  void take(std::int64_t ns, Sample&& sample) {
    if (written_ > 0 && ns <= last_ns_) {
      ++refused_;
      if (refuse_) refuse_(std::move(sample));
      return;
    }
    origin_.fix();
    if (!writer_) writer_ = open_();
    write_(*writer_, origin_.t_s(ns), std::move(sample));
    if (written_ == 0) first_ns_ = ns;
    last_ns_ = ns;
    ++written_;
  }

  StampOrderBuffer<Sample> buffer_;
  TimeOrigin& origin_;
  Open open_;
  Write write_;
  Refuse refuse_;
  std::unique_ptr<Writer> writer_;
  long written_ = 0, refused_ = 0;
  std::int64_t first_ns_ = 0, last_ns_ = 0;
};

using PoseSink = OrderedSink<Pose, io::TumStreamWriter>;
/// A controller's tracking/controller_<k>.tum.
PoseSink make_pose_sink(const std::filesystem::path& staging, int controller, const std::string& origin_text,
                        std::int64_t window_ns, TimeOrigin& origin);

/// An IMU sample without its time: angular rate (rad/s) and specific force (m/s^2).
struct ImuReading {
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();
};
using ImuSink = OrderedSink<ImuReading, io::ImuCsvStreamWriter>;
/// Device d's tracking/imu_<d>.csv.
ImuSink make_imu_sink(const std::filesystem::path& staging, int device, const std::string& origin_text,
                      std::int64_t window_ns, TimeOrigin& origin);

using ImageSink = OrderedSink<std::string, io::ImagesCsvStreamWriter>;
/// images/images.csv; an image refused for its stamp loses its PNG (images/NAME).
ImageSink make_image_sink(const std::filesystem::path& staging, std::int64_t window_ns, TimeOrigin& origin);

}  // namespace camstick::ros2
