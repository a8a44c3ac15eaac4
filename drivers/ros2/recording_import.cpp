#include "drivers/ros2/recording_import.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "core/errors.h"
#include "core/io/counts_text.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "core/system/interrupt.h"
#include "core/version.h"
#include "drivers/ros1/carried_dataset.h"
#include "drivers/ros2/bag_directory.h"
#include "drivers/ros2/image_files.h"
#include "drivers/ros2/import_sinks.h"
#include "drivers/ros2/import_topics.h"
#include "drivers/ros2/mcap_reader.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/ros2/sqlite_bag_reader.h"
#include "drivers/tf/tf_tracker_stream.h"

namespace camstick::ros2 {

namespace fs = std::filesystem;

namespace {

/// A damaged recording could name a new frame or reason in every message: beyond this
/// many distinct keys the counts go under one "other" key.
constexpr std::size_t kMaxReasonKeys = 1000;

void count(std::map<std::string, long>& counts, const std::string& key) {
  if (counts.size() < kMaxReasonKeys || counts.count(key)) {
    ++counts[key];
  } else {
    ++counts["(further keys, not listed)"];
  }
}

std::string storage_of(const MessageStream& stream) {
  if (const auto* dir = dynamic_cast<const BagDirectoryReader*>(&stream)) {
    const std::size_t n = dir->files().size();
    const bool mcap = n > 0 && dir->files().front().extension() == ".mcap";
    return fmt::format("rosbag2 directory of {} {} file{}", n, mcap ? "MCAP" : "sqlite3", n == 1 ? "" : "s");
  }
  if (dynamic_cast<const McapReader*>(&stream)) return "MCAP";
  if (dynamic_cast<const SqliteBagReader*>(&stream)) return "rosbag2 sqlite3";
  return "ROS 2 recording";
}

/// The import's state: one message at a time goes to its stream.
class Importer {
 public:
  Importer(const fs::path& recording, const fs::path& staging, const RecordingImportOptions& options,
           RecordingImportSummary& summary)
      : file_(recording.string()),
        staging_(staging),
        options_(options),
        summary_(summary),
        topics_(options, file_),
        origin_text_("imported from " + recording.string()),
        poses_{make_pose_sink(staging, 1, origin_text_, options.window_ns, origin_),
               make_pose_sink(staging, 2, origin_text_, options.window_ns, origin_)},
        images_(make_image_sink(staging, options.window_ns, origin_)) {
    if (topics_.from_tf()) {
      drivers::TfTrackerStream::Options o;
      o.target_frame = options.world_frame;
      o.tracker_frames = {options.tracker_frames[0], options.tracker_frames[1]};
      o.window_ns = options.window_ns;
      tf_.emplace(o);
    }
  }

  void run(MessageStream& stream) {
    topics_.check_declared(stream.topics());
    auto last_progress = std::chrono::steady_clock::now();
    while (const BagMessage* m = stream.next()) {
      if ((++summary_.messages & 1023) == 0) {
        system::throw_if_interrupted();
        const auto now = std::chrono::steady_clock::now();
        if (options_.progress && now - last_progress > std::chrono::milliseconds(500)) {
          options_.progress(stream.fraction_read());
          last_progress = now;
        }
      }
      handle(*m, stream);
    }
    topics_.check_seen(stream.topics());
    finish(stream);
  }

  /// The carried dataset, when the recording is a camstick export.
  const std::optional<drivers::CarriedDataset>& carried() const { return carried_; }
  const std::optional<FisheyeCamera>& info_camera() const { return info_camera_; }
  const TimeOrigin& origin() const { return origin_; }
  const std::array<PoseSink, 2>& poses() const { return poses_; }
  const ImageSink& images() const { return images_; }
  const std::map<int, ImuSink>& imus() const { return imus_; }
  const ImportTopics& topics() const { return topics_; }
  /// The intrinsics come from elsewhere (--camera): CameraInfo is not judged.
  void camera_given() { camera_given_ = true; }

 private:
  void handle(const BagMessage& m, const MessageStream& stream) {
    const TopicUse& use = topics_.use(m.topic, m.type_name, stream);
    switch (use.role) {
      case TopicRole::kOther: count(summary_.other_messages, fmt::format("{} [{}]", m.topic, m.type_name)); return;
      case TopicRole::kTf:
      case TopicRole::kTfStatic: return tf_message(m, use.role == TopicRole::kTfStatic);
      case TopicRole::kPose: return pose_message(m, use.controller);
      case TopicRole::kImu: return imu_message(m, use);
      case TopicRole::kCamera: return camera_message(m, use.camera_info_too);
      case TopicRole::kCameraInfo: return camera_info(std::get<msg::CameraInfo>(m.decode()), m.topic);
      case TopicRole::kCarriedDataset: {
        const std::string where = std::string(m.where);
        carried_ = drivers::parse_carried_dataset(std::get<msg::String>(m.decode()).data, where);
        origin_.set_carried(carried_->time_origin_ns, where);
        return;
      }
      case TopicRole::kImageFile: {
        // A camstick export names each image at its stamp, before its pixels (when it has
        // a PNG): images.csv is these names, whether or not their pixels follow.
        std::string name = std::get<msg::String>(m.decode()).data;
        carried_names_[m.log_time_ns] = name;
        while (!carried_names_.empty() && carried_names_.begin()->first < m.log_time_ns - options_.window_ns) {
          carried_names_.erase(carried_names_.begin());
        }
        if (carried_) images_.push(m.log_time_ns, std::move(name));
        return;
      }
    }
  }

  void refuse(std::string_view topic, const std::string& what, const std::string& reason) {
    count(summary_.refused,
          what.empty() ? fmt::format("{}: {}", topic, reason) : fmt::format("{} [{}]: {}", topic, what, reason));
  }

  /// The stamp of a sample's header in ns, or the refusal (invalid nanosec, or zero: ROS's "not set").
  std::optional<std::int64_t> sample_stamp(const msg::Time& stamp, std::string_view topic, const std::string& what) {
    const Checked<std::int64_t> ns = stamp_ns(stamp);
    if (!ns) {
      refuse(topic, what, ns.refusal.reason);
      return std::nullopt;
    }
    if (*ns.value == 0) {
      refuse(topic, what, "zero_stamp");
      return std::nullopt;
    }
    return *ns.value;
  }

  void tf_message(const BagMessage& m, bool is_static) {
    const msg::TFMessage tf = std::get<msg::TFMessage>(m.decode());
    for (const msg::TransformStamped& t : tf.transforms) {
      const std::string edge = fmt::format("{} -> {}", drivers::normalized_frame(t.header.frame_id),
                                           drivers::normalized_frame(t.child_frame_id));
      const Checked<Pose> pose = pose_from_msg(t.transform);
      if (!pose) {
        refuse(m.topic, edge, pose.refusal.reason);
        continue;
      }
      drivers::StampedTransform st{0, t.header.frame_id, t.child_frame_id, *pose.value};
      try {
        if (is_static) {
          tf_->add_static(st);  // valid for all time: its stamp is not used
        } else {
          const std::optional<std::int64_t> ns = sample_stamp(t.header.stamp, m.topic, edge);
          if (!ns) continue;
          st.stamp_ns = *ns;
          tf_->add_dynamic(st);
        }
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}", m.where, e.what()));
      }
    }
    take_tf();
  }

  void take_tf() {
    for (const drivers::TrackerPose& p : tf_->take_ready()) poses_[p.tracker].push(p.stamp_ns, p.T_target_tracker);
  }

  void pose_message(const BagMessage& m, int k) {
    const DecodedMessage decoded = m.decode();
    const auto checked = [&](const auto& message) -> std::optional<std::pair<std::int64_t, Pose>> {
      const std::optional<std::int64_t> ns = sample_stamp(message.header.stamp, m.topic, "");
      if (!ns) return std::nullopt;
      const Checked<PoseSample> sample = sample_from_msg(message, k + 1, *ns);
      if (!sample) {
        refuse(m.topic, "", sample.refusal.reason);
        return std::nullopt;
      }
      return std::make_pair(*ns, sample.value->T_W_H);
    };
    std::optional<std::pair<std::int64_t, Pose>> s;
    if (const auto* p = std::get_if<msg::PoseStamped>(&decoded)) s = checked(*p);
    if (const auto* p = std::get_if<msg::PoseWithCovarianceStamped>(&decoded)) s = checked(*p);
    if (const auto* p = std::get_if<msg::TransformStamped>(&decoded)) s = checked(*p);
    if (s) poses_[k].push(s->first, s->second);
  }

  void imu_message(const BagMessage& m, const TopicUse& use) {
    const msg::Imu imu = std::get<msg::Imu>(m.decode());
    bool used = false;
    for (std::size_t i : use.imus) {
      const ImuSource& source = topics_.imus()[i];
      if (!source.frame_id.empty() && source.frame_id != imu.header.frame_id) continue;
      used = true;
      const std::optional<std::int64_t> ns = sample_stamp(imu.header.stamp, m.topic, imu.header.frame_id);
      if (!ns) continue;
      const Checked<ImuSample> sample = imu_from_msg(imu, source.device, *ns);
      if (!sample) {
        refuse(m.topic, imu.header.frame_id, sample.refusal.reason);
        continue;
      }
      imu_sink(source.device).push(*ns, ImuReading{sample.value->gyro_rad_s, sample.value->accel_m_s2});
    }
    if (!used)
      count(summary_.other_messages, fmt::format("{} [frame_id {}, no tracker's IMU]", m.topic, imu.header.frame_id));
  }

  ImuSink& imu_sink(int device) {
    auto it = imus_.find(device);
    if (it == imus_.end()) {
      it = imus_.emplace(device, make_imu_sink(staging_, device, origin_text_, options_.window_ns, origin_)).first;
    }
    return it->second;
  }

  void camera_message(const BagMessage& m, bool camera_info_too) {
    const DecodedMessage decoded = m.decode();
    const msg::Header& header = std::visit(
        [](const auto& v) -> const msg::Header& {
          if constexpr (requires { v.header; }) {
            return v.header;
          } else {
            throw std::logic_error("camera message without header");
          }
        },
        decoded);
    const std::optional<std::int64_t> ns = sample_stamp(header.stamp, m.topic, "");
    if (!ns) return;
    std::string name = fmt::format("{:06d}.png", camera_messages_++);
    if (const auto carried = carried_names_.find(*ns); carried != carried_names_.end()) {
      name = carried->second;
      carried_names_.erase(carried);
    } else if (carried_) {
      throw InputError(
          fmt::format("{}: an image at {} ns without its /camstick/image_file name (expected one at the "
                      "same stamp before it, as camstick's export writes)",
                      m.where, *ns));
    }
    const auto* info = std::get_if<msg::CameraInfo>(&decoded);
    if (info == nullptr) {
      const fs::path png = staging_ / "images" / name;
      if (name.find('/') != std::string::npos || name.find("..") != std::string::npos || fs::exists(png)) {
        throw InputError(
            fmt::format("{}: image file name '{}' is used twice or is not a plain file name", m.where, name));
      }
      fs::create_directories(png.parent_path());
      if (const auto* image = std::get_if<msg::Image>(&decoded)) write_image_png(*image, png, std::string(m.where));
      if (const auto* image = std::get_if<msg::CompressedImage>(&decoded)) {
        write_image_png(*image, png, std::string(m.where));
      }
      ++summary_.images_written;
    } else if (camera_info_too) {
      camera_info(*info, m.topic);
    }
    if (!carried_) images_.push(*ns, std::move(name));  // a camstick export lists them on /camstick/image_file
  }

  void camera_info(const msg::CameraInfo& info, std::string_view topic) {
    if (carried_ || camera_given_) return;  // the intrinsics come from elsewhere
    if (std::all_of(info.k.begin(), info.k.end(), [](double v) { return v == 0.0; })) {
      refuse(topic, "", "uncalibrated (k all zeros)");
      return;
    }
    const Checked<FisheyeCamera> camera = camera_from_msg(info, options_.max_incidence_deg);
    if (!camera) {
      refuse(topic, "", camera.refusal.reason);
      return;
    }
    if (!info_camera_) {
      info_camera_ = *camera.value;
    } else if (format_camera(*info_camera_) != format_camera(*camera.value)) {
      refuse(topic, "", "intrinsics differ from the first CameraInfo");
    }
  }

  static std::string format_camera(const FisheyeCamera& c) {
    return fmt::format("{} {} {} {} {} {} {} {} {} {}", c.width_px, c.height_px, c.fx_px, c.fy_px, c.cx_px, c.cy_px,
                       c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3]);
  }

  void finish(const MessageStream& stream) {
    if (tf_) {
      try {
        tf_->finish();
      } catch (const InputError& e) {
        throw InputError(
            fmt::format("{}: {}; the recording's topics: {}", file_, e.what(), list_topics(stream.topics())));
      }
      take_tf();
      for (int k = 0; k < 2; ++k) {
        summary_.tf_rejected[k] = tf_->rejected(k);
        summary_.tf_paths[k] = tf_->path_text(k);
      }
      summary_.tf_ignored = tf_->ignored();
    }
    for (PoseSink& p : poses_) p.finish();
    for (auto& [device, sink] : imus_) sink.finish();
    images_.finish();
  }

  std::string file_;
  fs::path staging_;
  const RecordingImportOptions& options_;
  RecordingImportSummary& summary_;
  ImportTopics topics_;
  TimeOrigin origin_;
  std::string origin_text_;
  std::array<PoseSink, 2> poses_;
  std::map<int, ImuSink> imus_;
  ImageSink images_;
  std::optional<drivers::TfTrackerStream> tf_;
  std::optional<drivers::CarriedDataset> carried_;
  std::map<std::int64_t, std::string> carried_names_;
  std::optional<FisheyeCamera> info_camera_;
  long camera_messages_ = 0;
  bool camera_given_ = false;
};

double rate_hz(long samples, std::int64_t first_ns, std::int64_t last_ns) {
  return samples > 1 && last_ns > first_ns
             ? static_cast<double>(samples - 1) / (1e-9 * static_cast<double>(last_ns - first_ns))
             : 0.0;
}

/// Streams that start more than this far apart are on different clocks (libsurvive_ros2's
/// device time beside a camera's ROS time): no fusion of them is meaningful as recorded.
constexpr std::int64_t kClockMismatchNs = 1'000'000'000'000;

/// The warning when the streams' first stamps lie that far apart, else "".
std::string clock_mismatch(const Importer& importer) {
  std::vector<std::pair<std::string, std::int64_t>> starts;
  for (int k = 0; k < 2; ++k) {
    if (importer.poses()[k].written() > 0)
      starts.emplace_back(fmt::format("controller {}", k + 1), importer.poses()[k].first_ns());
  }
  for (const auto& [device, sink] : importer.imus()) {
    if (sink.written() > 0) starts.emplace_back(fmt::format("IMU {}", device), sink.first_ns());
  }
  if (importer.images().written() > 0) starts.emplace_back("the camera", importer.images().first_ns());
  if (starts.size() < 2) return "";
  const auto [lo, hi] = std::minmax_element(starts.begin(), starts.end(),
                                            [](const auto& a, const auto& b) { return a.second < b.second; });
  if (hi->second - lo->second <= kClockMismatchNs) return "";
  return fmt::format(
      "{} starts at {} ns and {} at {} ns, {:.0f} s apart: stamped by different clocks (libsurvive_ros2 stamps with "
      "the device's time since the driver started); their samples cannot be fused as recorded",
      lo->first, lo->second, hi->first, hi->second, 1e-9 * static_cast<double>(hi->second - lo->second));
}

}  // namespace

bool is_ros2_recording(const fs::path& path) {
  if (fs::is_regular_file(path)) return path.extension() == ".mcap" || path.extension() == ".db3";
  if (!fs::is_directory(path)) return false;
  if (fs::exists(path / "metadata.yaml")) return true;
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(path, error)) {
    if (e.path().extension() == ".mcap" || e.path().extension() == ".db3") return true;
  }
  return false;
}

RecordingImportSummary import_recording(const fs::path& recording, const fs::path& out_dir,
                                        const RecordingImportOptions& options,
                                        const std::optional<FisheyeCamera>& camera, const std::string& camera_source,
                                        const std::string& command, const std::vector<fs::path>& other_inputs) {
  // The dataset is one output set, refused before anything is read when it is, holds or
  // lies in an input, or holds files `import` did not write.
  io::OutputRules rules;
  rules.inputs = {recording};
  rules.inputs.insert(rules.inputs.end(), other_inputs.begin(), other_inputs.end());
  io::OutputSet set(out_dir, command, rules);
  const std::unique_ptr<MessageStream> stream = open_recording(recording);
  RecordingImportSummary summary;
  summary.storage = storage_of(*stream);
  Importer importer(recording, set.staging(), options, summary);
  if (camera) importer.camera_given();
  importer.run(*stream);

  const StreamReport& report = stream->report();
  summary.bytes_lost = report.bytes_lost;
  summary.warnings = report.warnings;
  const std::string file = recording.string();
  for (int k = 0; k < 2; ++k) {
    const PoseSink& p = importer.poses()[k];
    summary.samples[k] = p.written();
    summary.out_of_order[k] = p.refused();
    if (p.written() > 0) continue;
    if (options.controller_topics) {
      throw InputError(
          fmt::format("{}: topic {} has no usable messages{}", file, (*options.controller_topics)[k],
                      summary.refused.empty() ? "" : " (refused: " + io::counts_text(summary.refused) + ")"));
    }
    throw InputError(fmt::format("{}: no pose of {} in {} from tf (path {}; samples without a pose: {})", file,
                                 options.tracker_frames[k], options.world_frame, summary.tf_paths[k],
                                 io::counts_text(summary.tf_rejected[k])));
  }
  for (const auto& [device, sink] : importer.imus()) {
    summary.imu_samples[device] = sink.written();
    summary.imu_out_of_order[device] = sink.refused();
  }
  for (const ImuSource& s : importer.topics().imus()) {
    const std::string name = s.frame_id.empty() ? s.topic : fmt::format("{} [frame {}]", s.topic, s.frame_id);
    if (importer.imus().count(s.device)) {
      summary.imu_topics[s.device] = name;
    } else if (options.imus) {
      summary.imus_without_samples[s.device] = name;
    }
  }
  const std::string clocks = clock_mismatch(importer);
  if (!clocks.empty()) summary.warnings.push_back(file + ": " + clocks);
  summary.images = importer.images().written();
  summary.images_out_of_order = importer.images().refused();
  summary.camera_topic = importer.topics().camera_topic();
  summary.camera_info_topic = importer.topics().camera_info_topic();
  summary.time_origin_ns = importer.origin().ns();

  DatasetMetadata metadata;
  if (importer.carried()) {
    metadata = io::parse_metadata(importer.carried()->dataset_yaml, file + " (" + drivers::kCarriedDatasetTopic + ")");
    summary.carried_dataset = true;
    if (camera) {
      throw InputError(fmt::format("{}: the recording's dataset.yaml has a camera already (expected no --camera {})",
                                   file, camera_source));
    }
  } else {
    const PoseSink& c1 = importer.poses()[0];
    const ImageSink& images = importer.images();
    metadata.source = "rosbag2";
    metadata.camstick_version = version();
    metadata.commit = git_commit();
    metadata.time_origin_ns = summary.time_origin_ns;
    metadata.tracking_hz = rate_hz(c1.written(), c1.first_ns(), c1.last_ns());
    metadata.camera_hz = rate_hz(images.written(), images.first_ns(), images.last_ns());
    metadata.provenance["recording"] = file;
    metadata.provenance["storage"] = summary.storage;
    metadata.provenance["controllers"] =
        options.controller_topics
            ? fmt::format("topics {}, {}", (*options.controller_topics)[0], (*options.controller_topics)[1])
            : fmt::format("tf {}; {}", summary.tf_paths[0], summary.tf_paths[1]);
    for (const auto& [device, topic] : summary.imu_topics) {
      metadata.provenance[fmt::format("imu_{}", device)] = fmt::format("{} (in the frame it is published in)", topic);
    }
    if (!summary.camera_topic.empty()) metadata.provenance["camera_topic"] = summary.camera_topic;
    if (!summary.refused.empty()) metadata.provenance["refused"] = io::counts_text(summary.refused);
    if (!clocks.empty()) metadata.provenance["clocks"] = clocks;
    if (summary.bytes_lost > 0) {
      metadata.provenance["cut"] = fmt::format("{} bytes lost at the end (recorder killed?)", summary.bytes_lost);
    }
    if (camera) {
      metadata.camera = *camera;
      summary.intrinsics = camera_source;
    } else if (importer.info_camera()) {
      metadata.camera = *importer.info_camera();
      summary.intrinsics =
          fmt::format("{} (CameraInfo, max incidence {} deg as given)",
                      summary.camera_info_topic.empty() ? summary.camera_topic : summary.camera_info_topic,
                      options.max_incidence_deg);
    }
    if (!summary.intrinsics.empty()) metadata.provenance["camera"] = summary.intrinsics;
  }
  io::write_dataset_yaml(metadata, set.staging());
  set.commit();
  return summary;
}

}  // namespace camstick::ros2
