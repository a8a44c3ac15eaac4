#include <fmt/format.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <vector>

#include <boost/make_shared.hpp>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "core/system/interrupt.h"
#include "core/system/progress.h"
#include "drivers/ros1/bag.h"
#include "drivers/ros1/bag_structure.h"
#include "drivers/ros1/carried_dataset.h"
#include "drivers/ros1/conversions.h"
#include "drivers/ros1/decoded_values.h"
#include "drivers/ros1/image_conversion.h"
#include "drivers/ros1/message_bounds.h"
#include "drivers/tf/tf_tracker_stream.h"

namespace camstick::drivers {
namespace {

constexpr const char* kDatasetTopic = kCarriedDatasetTopic;

/// The message as M, or null when it is another type; its array lengths are checked
/// first (message_bounds.h), since roscpp would allocate whatever a damaged count says.
template <class M>
boost::shared_ptr<M> checked_instance(const rosbag::MessageInstance& m, const std::filesystem::path& bag) {
  if (!m.isType<M>()) return nullptr;
  std::vector<std::uint8_t> bytes(m.size());
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(out);
  check_message_array_lengths(
      m.getDataType(), bytes.data(), bytes.size(),
      fmt::format("{}: {} message on {} at {} s", bag.string(), m.getDataType(), m.getTopic(), m.getTime().toSec()));
  auto message = boost::make_shared<M>();
  ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::deserialize(in, *message);
  return message;
}

std::string list_topics(const std::map<std::string, std::string>& topics) {
  std::string out;
  for (const auto& [topic, type] : topics) out += fmt::format("{}{} [{}]", out.empty() ? "" : ", ", topic, type);
  return out.empty() ? "no topics" : out;
}

/// A used topic's message whose connection names its type but not its definition's
/// md5sum: a damaged connection record (librosbag would not decode it).
constexpr const char* kNotItsType = "its connection's md5sum is not that of its type";

/// The message's decoding failed: bad input naming the message (librosbag's and
/// roscpp's exceptions say only what overran).
[[noreturn]] void throw_damaged_message(const std::filesystem::path& path, const rosbag::MessageInstance& m, long index,
                                        const std::string& what) {
  throw InputError(
      fmt::format("{}: message {} on {} ({}, received at {:.9f} s) is damaged: {} (expected a "
                  "complete {} message)",
                  path.string(), index, m.getTopic(), m.getDataType(), m.getTime().toSec(), what, m.getDataType()));
}

/// One bag's import in its steps: which topics to read, the messages in order, the tf
/// tree's end, and the dataset from what was read.
class BagReader {
 public:
  BagReader(const std::filesystem::path& path, const BagTopics& topics, BagImportSummary& summary)
      : path_(path), topics_(topics), summary_(summary) {
    check_bag_structure(path);  // before librosbag trusts the file's lengths
    bag_.open(path.string(), rosbag::bagmode::Read);
    rosbag::View all(bag_);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) types_[c->topic] = c->datatype;
  }

  /// The topics to read, each checked for its type; the tf tree when the controllers come from tf.
  void choose_topics() {
    if (topics_.controller_topics) {
      for (const std::string& t : *topics_.controller_topics) {
        require(t, {"geometry_msgs/PoseStamped", "geometry_msgs/PoseWithCovarianceStamped"});
        used_.push_back(t);
      }
    } else {
      require("/tf", {"tf2_msgs/TFMessage"});
      used_.push_back("/tf");
      if (types_.count("/tf_static")) {
        require("/tf_static", {"tf2_msgs/TFMessage"});
        used_.push_back("/tf_static");
      }
      TfTrackerStream::Options o;
      o.target_frame = topics_.world_frame;
      o.tracker_frames = {topics_.controller_frames[0], topics_.controller_frames[1]};
      o.window_ns = topics_.tf_window_ns;
      tf_stream_.emplace(o);
    }
    camera_ = topics_.camera_topic;
    if (camera_.empty()) {
      if (types_.count("/camera/image_raw")) camera_ = "/camera/image_raw";
      else if (types_.count("/camera/camera_info")) camera_ = "/camera/camera_info";
    }
    if (!camera_.empty()) {
      require(camera_, {"sensor_msgs/Image", "sensor_msgs/CameraInfo"});
      used_.push_back(camera_);
    }
    summary_.camera_topic = camera_;
    if (types_.count(kDatasetTopic) && types_[kDatasetTopic] == "std_msgs/String") used_.push_back(kDatasetTopic);
  }

  /// Every message in the bag's order; those of other topics are counted by topic.
  void read_messages() {
    rosbag::View view(bag_);
    const double total = static_cast<double>(std::max<std::uint32_t>(1, view.size()));
    long index = 0;
    for (const rosbag::MessageInstance& m : view) {
      ++index;
      if (index % 1024 == 0) {
        system::throw_if_interrupted();
        system::report_progress(static_cast<double>(index) / total);
      }
      const std::string& topic = m.getTopic();
      if (std::find(used_.begin(), used_.end(), topic) == used_.end()) {
        ++summary_.other_messages[topic];
        continue;
      }
      try {
        if (topic == kDatasetTopic) read_carried_dataset(m);
        else if (topic == camera_) read_camera(m, index);
        else if (topics_.controller_topics) read_pose(m, index);
        else read_tf(m, index);
      } catch (const ros::Exception& e) {
        throw_damaged_message(path_, m, index, e.what());
      }
    }
  }

  /// The tf tree's last poses and its counts; then every controller must have samples.
  void finish() {
    if (tf_stream_) {
      try {
        tf_stream_->finish();
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}", path_.string(), e.what()));
      }
      take_tf();
      for (int k = 0; k < 2; ++k) {
        summary_.tf_rejected[k] = tf_stream_->rejected(k);
        summary_.tf_paths[k] = tf_stream_->path_text(k);
      }
      summary_.tf_ignored = tf_stream_->ignored();
    }
    for (int k = 0; k < 2; ++k) {
      if (!samples_[k].empty()) continue;
      if (topics_.controller_topics) {
        throw InputError(fmt::format("{}: topic {} has no usable messages{}", path_.string(),
                                     (*topics_.controller_topics)[k],
                                     summary_.rejected.empty() ? "" : " (every one refused for its values)"));
      }
      std::string reasons;
      for (const auto& [reason, n] : summary_.tf_rejected[k]) {
        reasons += fmt::format("{}{} {}", reasons.empty() ? "" : ", ", n, reason);
      }
      throw InputError(fmt::format("{}: no pose of {} in {} from tf (path {}; samples without a pose: {})",
                                   path_.string(), topics_.controller_frames[k], topics_.world_frame,
                                   summary_.tf_paths[k], reasons.empty() ? "none" : reasons));
    }
  }

  /// The dataset of what was read, times in s since the origin; images as PNG into
  /// `png_directory` when it is set.
  Dataset dataset(const std::filesystem::path& png_directory) {
    // The origin: the one a camstick export carried, else the whole second of the first stamp.
    std::int64_t first = samples_[0].front().ns;
    for (const auto& s : samples_)
      for (const NsPose& p : s) first = std::min(first, p.ns);
    for (std::int64_t ns : image_ns_) first = std::min(first, ns);
    const std::int64_t origin = carried_origin_ ? *carried_origin_ : first / 1000000000LL * 1000000000LL;
    summary_.time_origin_ns = origin;
    Dataset d;
    add_controllers(d, origin);
    add_images(d, origin, png_directory);
    add_metadata(d, origin);
    return d;
  }

 private:
  struct NsPose {
    std::int64_t ns;
    Pose pose;
  };

  void require(const std::string& topic, const std::set<std::string>& allowed) {
    const auto it = types_.find(topic);
    if (it == types_.end()) {
      throw InputError(fmt::format("{}: no topic {} (the bag has: {})", path_.string(), topic, list_topics(types_)));
    }
    if (!allowed.count(it->second)) {
      std::string expected;
      for (const std::string& a : allowed) expected += (expected.empty() ? "" : " or ") + a;
      throw InputError(fmt::format("{}: topic {} is {} (expected {})", path_.string(), topic, it->second, expected));
    }
  }

  void refuse(const std::string& what, const std::string& problem) { ++summary_.rejected[what + ": " + problem]; }

  void take_tf() {
    for (const TrackerPose& p : tf_stream_->take_ready())
      samples_[p.tracker].push_back({p.stamp_ns, p.T_target_tracker});
  }

  void read_carried_dataset(const rosbag::MessageInstance& m) {
    const auto text = m.instantiate<std_msgs::String>();
    if (!text) throw InputError(fmt::format("{}: {} is not a std_msgs/String message", path_.string(), kDatasetTopic));
    const CarriedDataset carried = parse_carried_dataset(text->data, path_.string() + " (" + kDatasetTopic + ")");
    carried_origin_ = carried.time_origin_ns;
    carried_yaml_ = carried.dataset_yaml;
  }

  void read_camera(const rosbag::MessageInstance& m, long index) {
    const auto image = checked_instance<sensor_msgs::Image>(m, path_);
    const auto info = image ? nullptr : checked_instance<sensor_msgs::CameraInfo>(m, path_);
    if (!image && !info) throw_damaged_message(path_, m, index, kNotItsType);
    const ros::Time& stamp = image ? image->header.stamp : info->header.stamp;
    if (const std::string problem = stamp_problem(stamp, false); !problem.empty()) {
      refuse(m.getTopic(), problem);
      return;
    }
    image_ns_.push_back(to_ns(stamp));
    if (image) images_.push_back(image);
  }

  void read_pose(const rosbag::MessageInstance& m, long index) {
    const int k = m.getTopic() == (*topics_.controller_topics)[0] ? 0 : 1;
    const auto p = checked_instance<geometry_msgs::PoseStamped>(m, path_);
    const auto pc = p ? nullptr : checked_instance<geometry_msgs::PoseWithCovarianceStamped>(m, path_);
    if (!p && !pc) throw_damaged_message(path_, m, index, kNotItsType);
    const ros::Time& stamp = p ? p->header.stamp : pc->header.stamp;
    const CheckedPose pose = checked_pose(p ? p->pose : pc->pose.pose);
    const std::string problem = stamp_problem(stamp, false);
    if (!problem.empty() || !pose.ok()) {
      refuse(m.getTopic(), problem.empty() ? pose.problem : problem);
      return;
    }
    samples_[k].push_back({to_ns(stamp), pose.T});
  }

  void read_tf(const rosbag::MessageInstance& m, long index) {
    const auto tf = checked_instance<tf2_msgs::TFMessage>(m, path_);
    if (!tf) throw_damaged_message(path_, m, index, kNotItsType);
    const std::string& topic = m.getTopic();
    const bool is_static = topic == "/tf_static";
    for (const geometry_msgs::TransformStamped& t : tf->transforms) {
      const std::string edge =
          fmt::format("{} {} -> {}", topic, normalized_frame(t.header.frame_id), normalized_frame(t.child_frame_id));
      // A static transform holds for all time: its stamp is not used.
      const std::string problem = stamp_problem(t.header.stamp, is_static);
      const CheckedPose pose = checked_pose(t.transform);
      if (!problem.empty() || !pose.ok()) {
        refuse(edge, problem.empty() ? pose.problem : problem);
        continue;
      }
      const StampedTransform st{to_ns(t.header.stamp), t.header.frame_id, t.child_frame_id, pose.T};
      try {
        if (is_static) tf_stream_->add_static(st);
        else tf_stream_->add_dynamic(st);
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: message {} on {} at {:.9f} s: {}", path_.string(), index, topic,
                                     m.getTime().toSec(), e.what()));
      }
    }
    take_tf();
  }

  void add_controllers(Dataset& d, std::int64_t origin) {
    for (int k = 0; k < 2; ++k) {
      std::stable_sort(samples_[k].begin(), samples_[k].end(),
                       [](const NsPose& a, const NsPose& b) { return a.ns < b.ns; });
      Trajectory& out = k == 0 ? d.controller_1 : d.controller_2;
      std::int64_t previous = 0;
      for (const NsPose& s : samples_[k]) {
        if (!out.empty() && s.ns <= previous) {
          ++summary_.repeated_or_older[k];
          continue;
        }
        previous = s.ns;
        out.push_back({static_cast<double>(s.ns - origin) * 1e-9, s.pose});
      }
      summary_.samples[k] = static_cast<long>(out.size());
    }
  }

  void add_images(Dataset& d, std::int64_t origin, const std::filesystem::path& png_directory) {
    if (!png_directory.empty() && !images_.empty()) std::filesystem::create_directories(png_directory);
    std::int64_t previous_image = 0;
    for (size_t i = 0; i < image_ns_.size(); ++i) {
      if (!d.images.empty() && image_ns_[i] <= previous_image) {
        ++summary_.images_refused;  // images.csv needs strictly increasing stamps
        continue;
      }
      previous_image = image_ns_[i];
      const ImageStamp stamp{static_cast<double>(image_ns_[i] - origin) * 1e-9, fmt::format("{:06d}.png", i)};
      if (!png_directory.empty() && !images_.empty()) {
        const cv::Mat mat = image_to_mat(*images_[i], fmt::format("{}: {} message {}", path_.string(), camera_, i + 1));
        if (!cv::imwrite((png_directory / stamp.file).string(), mat)) {
          throw std::runtime_error((png_directory / stamp.file).string() + ": cannot write PNG");
        }
        ++summary_.images_written;
      }
      d.images.push_back(stamp);
    }
    summary_.images = static_cast<long>(d.images.size());
  }

  void add_metadata(Dataset& d, std::int64_t origin) const {
    if (!carried_yaml_.empty()) {
      d.metadata = io::parse_metadata(carried_yaml_, path_.string() + " (" + kDatasetTopic + ")");
      return;
    }
    const auto rate = [](const auto& t) {
      return t.size() > 1 ? static_cast<double>(t.size() - 1) / (t.back().t_s - t.front().t_s) : 0.0;
    };
    const std::string source =
        topics_.controller_topics
            ? fmt::format("topics {}, {}", (*topics_.controller_topics)[0], (*topics_.controller_topics)[1])
            : fmt::format("tf {}; {}", summary_.tf_paths[0], summary_.tf_paths[1]);
    // Times are s since time_origin_ns (the bag's first used stamp).
    d.metadata.source = "rosbag";
    d.metadata.time_origin_ns = origin;
    d.metadata.tracking_hz = rate(d.controller_1);
    d.metadata.camera_hz = rate(d.images);
    d.metadata.provenance = {{"bag", path_.string()}, {"controllers", source}, {"camera_topic", camera_}};
  }

  const std::filesystem::path& path_;
  const BagTopics& topics_;
  BagImportSummary& summary_;
  rosbag::Bag bag_;
  std::map<std::string, std::string> types_;  // topic -> message type
  std::vector<std::string> used_;
  std::string camera_;
  std::optional<TfTrackerStream> tf_stream_;
  std::array<std::vector<NsPose>, 2> samples_;
  std::vector<std::int64_t> image_ns_;
  std::vector<boost::shared_ptr<const sensor_msgs::Image>> images_;
  std::optional<std::int64_t> carried_origin_;
  std::string carried_yaml_;
};

Dataset read_bag_messages(const std::filesystem::path& path, const BagTopics& topics, BagImportSummary& summary,
                          const std::filesystem::path& png_directory) {
  BagReader reader(path, topics, summary);
  reader.choose_topics();
  reader.read_messages();
  reader.finish();
  return reader.dataset(png_directory);
}

}  // namespace

Dataset read_bag(const std::filesystem::path& path, const BagTopics& topics, BagImportSummary& summary,
                 const std::filesystem::path& png_directory) {
  // librosbag reports a damaged file (bad header, chunk, index) as rosbag::BagException and
  // a message that does not deserialise as ros::serialization::StreamOverrunException,
  // both ros::Exception, at open or at any later read: all of it is bad input.
  try {
    return read_bag_messages(path, topics, summary, png_directory);
  } catch (const ros::Exception& e) {
    throw InputError(fmt::format("{}: cannot read as a rosbag ({})", path.string(), e.what()));
  }
}

BagImportSummary import_bag(const std::filesystem::path& bag, const std::filesystem::path& out_dir,
                            const BagTopics& topics, const std::optional<FisheyeCamera>& camera,
                            const std::string& camera_source, const std::string& command) {
  io::OutputRules rules;
  rules.inputs = {bag};
  io::OutputSet set(out_dir, command, rules);
  BagImportSummary summary;
  Dataset d = read_bag(bag, topics, summary, set.path("images"));
  if (camera) {
    if (d.metadata.camera) {
      throw InputError(fmt::format("{}: the bag's dataset.yaml has a camera already (expected no --camera {})",
                                   bag.string(), camera_source));
    }
    d.metadata.camera = *camera;
    d.metadata.provenance["camera"] = camera_source;
  }
  // The whole directory (tracking, images, dataset.yaml) appears at once (core/io/output_set.h).
  io::write_dataset(d, set.staging(), "imported from " + bag.string());
  set.commit();
  return summary;
}

}  // namespace camstick::drivers
