#include "drivers/ros2/recording_export.h"

#include <fmt/format.h>

#include <fstream>
#include <queue>
#include <set>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/output_set.h"
#include "core/io/tum.h"
#include "core/system/interrupt.h"
#include "drivers/ros1/carried_dataset.h"
#include "drivers/ros2/bag_directory.h"
#include "drivers/ros2/mcap_reader.h"
#include "drivers/ros2/mcap_writer.h"
#include "drivers/ros2/message_checks.h"
#include "drivers/ros2/message_codec.h"

namespace camstick::ros2 {

namespace fs = std::filesystem;

namespace {

constexpr const char* kWorld = "world";

/// One sorted stream of the dataset, written message by message.
struct Source {
  int order = 0;  ///< at equal stamps, lower first
  std::size_t size = 0;
  std::function<std::int64_t(std::size_t)> stamp_ns;
  std::function<void(std::size_t)> write;
};

struct Cursor {
  std::int64_t ns;
  int order;
  std::size_t source, index;
  bool operator>(const Cursor& o) const { return ns != o.ns ? ns > o.ns : order > o.order; }
};

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read");
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), {});
}

/// "png" or "jpeg" by the file's magic bytes.
std::string image_format(const std::vector<std::uint8_t>& bytes, const fs::path& path) {
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::equal(kPng, kPng + 8, bytes.begin())) return "png";
  if (bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) return "jpeg";
  throw InputError(path.string() + ": neither a PNG nor a JPEG file (expected the dataset's image)");
}

class Exporter {
 public:
  Exporter(const Dataset& d, const FusedOutputs& fused, BagWriter& writer, RecordingExportSummary& summary)
      : d_(d), fused_(fused), writer_(writer), summary_(summary) {
    origin_ = d.metadata.time_origin_ns != 0 ? d.metadata.time_origin_ns : 1'000'000'000;
    summary_.time_origin_ns = origin_;
  }

  void run(const std::function<void(double)>& progress) {
    add_sources();
    std::priority_queue<Cursor, std::vector<Cursor>, std::greater<>> next;
    std::size_t total = 0;
    for (std::size_t s = 0; s < sources_.size(); ++s) {
      total += sources_[s].size;
      if (sources_[s].size > 0) next.push({sources_[s].stamp_ns(0), sources_[s].order, s, 0});
    }
    if (next.empty()) throw InputError(d_.directory.string() + ": nothing to export");
    const std::int64_t first_ns = next.top().ns;
    if (first_ns < 1) {
      throw InputError(
          fmt::format("{}: a stamp before the ROS time origin ({} ns; the dataset's time origin is {} "
                      "ns)",
                      d_.directory.string(), first_ns, origin_));
    }
    // The dataset first: an import reads it before any sample.
    write(drivers::kCarriedDatasetTopic, first_ns,
          encode_cdr(msg::String{drivers::format_carried_dataset(origin_, d_.metadata)}));
    std::size_t done = 0;
    while (!next.empty()) {
      const Cursor c = next.top();
      next.pop();
      sources_[c.source].write(c.index);
      if (c.index + 1 < sources_[c.source].size) {
        next.push({sources_[c.source].stamp_ns(c.index + 1), c.order, c.source, c.index + 1});
      }
      if ((++done & 1023) == 0) {
        system::throw_if_interrupted();
        if (progress) progress(static_cast<double>(done) / static_cast<double>(total));
      }
    }
    writer_.close();
  }

 private:
  std::int64_t ns(double t_s) const { return ns_at(t_s, origin_); }

  void topic(const std::string& name, std::string_view type, QosProfile qos = QosProfile::publisher_default()) {
    if (declared_.insert(name).second) writer_.add_topic({name, std::string(type), qos});
  }

  void write(const std::string& topic, std::int64_t log_ns, const std::vector<std::uint8_t>& cdr) {
    writer_.write(topic, log_ns, cdr);
    ++summary_.messages[topic];
  }

  void add_trajectory_sources(const Trajectory& t, int device) {
    if (t.empty()) return;
    const std::string frame = fmt::format("controller_{}", device);
    const std::string pose_topic = fmt::format("/camstick/{}/pose", frame);
    topic("/tf", msg::TFMessage::kTypeName);
    topic(pose_topic, msg::PoseStamped::kTypeName);
    sources_.push_back(
        {10 + device, t.size(), [&t, this](std::size_t i) { return ns(t[i].t_s); },
         [&t, frame, this](std::size_t i) {
           write("/tf", ns(t[i].t_s),
                 encode_cdr(msg::TFMessage{{transform_stamped_msg(t[i].pose, t[i].t_s, origin_, kWorld, frame)}}));
         }});
    sources_.push_back({20 + device, t.size(), [&t, this](std::size_t i) { return ns(t[i].t_s); },
                        [&t, pose_topic, this](std::size_t i) {
                          write(pose_topic, ns(t[i].t_s),
                                encode_cdr(pose_stamped_msg(t[i].pose, t[i].t_s, origin_, kWorld)));
                        }});
  }

  void add_sources() {
    topic(drivers::kCarriedDatasetTopic, msg::String::kTypeName, QosProfile::static_broadcaster());
    add_trajectory_sources(d_.controller_1, 1);
    add_trajectory_sources(d_.controller_2, 2);
    for (const auto& [device, samples] : d_.imu) {
      if (samples.empty()) continue;
      const std::string frame = device == 0 ? "camera" : fmt::format("controller_{}", device);
      const std::string name = fmt::format("/{}/imu", frame);
      topic(name, msg::Imu::kTypeName);
      const std::vector<ImuSample>& s = samples;
      sources_.push_back({30 + device, s.size(), [&s, this](std::size_t i) { return ns(s[i].t_s); },
                          [&s, name, frame, this](std::size_t i) {
                            write(name, ns(s[i].t_s), encode_cdr(imu_msg(s[i], origin_, frame)));
                          }});
    }
    add_image_sources();
    if (!fused_.camera.empty()) {
      topic("/tf", msg::TFMessage::kTypeName);
      const Trajectory& t = fused_.camera;
      sources_.push_back(
          {60, t.size(), [&t, this](std::size_t i) { return ns(t[i].t_s); },
           [&t, this](std::size_t i) {
             write("/tf", ns(t[i].t_s),
                   encode_cdr(msg::TFMessage{{transform_stamped_msg(t[i].pose, t[i].t_s, origin_, kWorld, "camera")}}));
           }});
    }
    for (const fusion::GroundTruthRow& row : fused_.per_image) {
      if (row.valid) valid_rows_.push_back(&row);
    }
    if (!valid_rows_.empty()) {
      topic("/camstick/camera_pose", msg::PoseWithCovarianceStamped::kTypeName);
      sources_.push_back({70, valid_rows_.size(), [this](std::size_t i) { return ns(valid_rows_[i]->t_s); },
                          [this](std::size_t i) {
                            const fusion::GroundTruthRow& r = *valid_rows_[i];
                            write("/camstick/camera_pose", ns(r.t_s),
                                  encode_cdr(pose_with_covariance_msg(r.T_W_C, r.covariance, r.t_s, origin_, kWorld)));
                          }});
    }
  }

  void add_image_sources() {
    if (d_.images.empty()) return;
    const std::vector<ImageStamp>& images = d_.images;
    topic("/camera/camera_info", msg::CameraInfo::kTypeName);
    topic("/camstick/image_file", msg::String::kTypeName);
    bool any_png = false;
    for (const ImageStamp& image : images) {
      if (!d_.directory.empty() && fs::exists(d_.directory / "images" / image.file)) any_png = true;
    }
    if (any_png) topic("/camera/image_raw/compressed", msg::CompressedImage::kTypeName);
    const auto stamp = [&images, this](std::size_t i) { return ns(images[i].t_s); };
    sources_.push_back({40, images.size(), stamp, [&images, this](std::size_t i) {
                          write("/camstick/image_file", ns(images[i].t_s), encode_cdr(msg::String{images[i].file}));
                        }});
    sources_.push_back({41, images.size(), stamp, [&images, this](std::size_t i) {
                          msg::CameraInfo info;
                          if (d_.metadata.camera) {
                            info = camera_info_msg(*d_.metadata.camera, images[i].t_s, origin_, "camera");
                          } else {
                            info.header = {time_from_ns(ns(images[i].t_s)), "camera"};
                          }
                          write("/camera/camera_info", ns(images[i].t_s), encode_cdr(info));
                        }});
    if (!any_png) return;
    sources_.push_back({42, images.size(), stamp, [&images, this](std::size_t i) {
                          const fs::path png = d_.directory / "images" / images[i].file;
                          if (!fs::exists(png)) return;
                          msg::CompressedImage m;
                          m.header = {time_from_ns(ns(images[i].t_s)), "camera"};
                          m.data = read_bytes(png);
                          m.format = image_format(m.data, png);
                          write("/camera/image_raw/compressed", ns(images[i].t_s), encode_cdr(m));
                          ++summary_.images_with_pixels;
                        }});
  }

  const Dataset& d_;
  const FusedOutputs& fused_;
  BagWriter& writer_;
  RecordingExportSummary& summary_;
  std::int64_t origin_ = 0;
  std::set<std::string> declared_;
  std::vector<Source> sources_;
  std::vector<const fusion::GroundTruthRow*> valid_rows_;
};

}  // namespace

RecordingExportSummary export_recording(const Dataset& dataset, const FusedOutputs& fused, BagWriter& writer,
                                        const std::function<void(double)>& progress) {
  RecordingExportSummary summary;
  Exporter(dataset, fused, writer, summary).run(progress);
  return summary;
}

RecordingExportSummary export_mcap(const Dataset& dataset, const FusedOutputs& fused, const fs::path& out_mcap,
                                   const std::function<void(double)>& progress) {
  // Written beside the target and renamed over it when whole; removed on an error or Ctrl-C.
  io::AtomicFileTarget target(out_mcap);
  RecordingExportSummary summary;
  {
    McapWriter writer(target.path());
    summary = export_recording(dataset, fused, writer, progress);
  }
  target.commit();
  return summary;
}

RecordingExportSummary export_rosbag2(const Dataset& dataset, const FusedOutputs& fused, const fs::path& out_dir,
                                      const std::string& command, const std::function<void(double)>& progress) {
  io::OutputRules rules;
  rules.inputs = {dataset.directory};
  io::OutputSet set(out_dir, command, rules);
  RecordingExportSummary summary;
  {
    std::string name = out_dir.filename().string();
    if (name.empty()) name = out_dir.parent_path().filename().string();
    BagDirectoryWriter writer(set.staging(), BagStorage::kSqlite3, {}, name);
    summary = export_recording(dataset, fused, writer, progress);
  }
  set.commit();
  return summary;
}

bool is_exported_mcap(const fs::path& path) {
  try {
    McapReader reader(path);
    for (const TopicInfo& t : reader.topics()) {
      if (t.name == drivers::kCarriedDatasetTopic) return true;
    }
    const BagMessage* first = reader.next();
    return first != nullptr && first->topic == drivers::kCarriedDatasetTopic;
  } catch (const InputError&) {
    return false;
  }
}

FusedOutputs read_fused_outputs(const Dataset& dataset, const fs::path& camera_tum) {
  FusedOutputs out;
  const fs::path tum = camera_tum.empty() ? dataset.directory / "fused/camera.tum" : camera_tum;
  if (!camera_tum.empty() || fs::exists(tum)) out.camera = io::read_tum(tum);
  const fs::path csv = dataset.directory / "fused/groundtruth_per_image.csv";
  if (!dataset.directory.empty() && fs::exists(csv)) {
    out.per_image = fusion::parse_groundtruth_csv(io::read_file(csv), csv.string());
  }
  return out;
}

}  // namespace camstick::ros2
