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

struct NsPose {
  std::int64_t ns;
  Pose pose;
};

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

Dataset read_bag_messages(const std::filesystem::path& path, const BagTopics& topics, BagImportSummary& summary,
                          const std::filesystem::path& png_directory) {
  check_bag_structure(path);  // before librosbag trusts the file's lengths
  rosbag::Bag bag;
  bag.open(path.string(), rosbag::bagmode::Read);
  std::map<std::string, std::string> types;  // topic -> message type
  {
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) types[c->topic] = c->datatype;
  }
  const auto require = [&](const std::string& topic, const std::set<std::string>& allowed) {
    const auto it = types.find(topic);
    if (it == types.end()) {
      throw InputError(fmt::format("{}: no topic {} (the bag has: {})", path.string(), topic, list_topics(types)));
    }
    if (!allowed.count(it->second)) {
      std::string expected;
      for (const std::string& a : allowed) expected += (expected.empty() ? "" : " or ") + a;
      throw InputError(fmt::format("{}: topic {} is {} (expected {})", path.string(), topic, it->second, expected));
    }
  };
  std::vector<std::string> used;
  std::optional<TfTrackerStream> tf_stream;
  if (topics.controller_topics) {
    for (const std::string& t : *topics.controller_topics) {
      require(t, {"geometry_msgs/PoseStamped", "geometry_msgs/PoseWithCovarianceStamped"});
      used.push_back(t);
    }
  } else {
    require("/tf", {"tf2_msgs/TFMessage"});
    used.push_back("/tf");
    if (types.count("/tf_static")) {
      require("/tf_static", {"tf2_msgs/TFMessage"});
      used.push_back("/tf_static");
    }
    TfTrackerStream::Options o;
    o.target_frame = topics.world_frame;
    o.tracker_frames = {topics.controller_frames[0], topics.controller_frames[1]};
    o.window_ns = topics.tf_window_ns;
    tf_stream.emplace(o);
  }
  std::string camera = topics.camera_topic;
  if (camera.empty()) {
    if (types.count("/camera/image_raw")) camera = "/camera/image_raw";
    else if (types.count("/camera/camera_info")) camera = "/camera/camera_info";
  }
  if (!camera.empty()) {
    require(camera, {"sensor_msgs/Image", "sensor_msgs/CameraInfo"});
    used.push_back(camera);
  }
  summary.camera_topic = camera;
  const bool has_dataset = types.count(kDatasetTopic) && types[kDatasetTopic] == "std_msgs/String";
  if (has_dataset) used.push_back(kDatasetTopic);

  std::array<std::vector<NsPose>, 2> samples;
  std::vector<std::int64_t> image_ns;
  std::vector<boost::shared_ptr<const sensor_msgs::Image>> images;
  std::optional<std::int64_t> carried_origin;
  std::string carried_yaml;
  const auto take_tf = [&] {
    for (const TrackerPose& p : tf_stream->take_ready()) samples[p.tracker].push_back({p.stamp_ns, p.T_target_tracker});
  };
  {
    rosbag::View view(bag);
    long index = 0;
    for (const rosbag::MessageInstance& m : view) {
      ++index;
      const std::string& topic = m.getTopic();
      if (std::find(used.begin(), used.end(), topic) == used.end()) {
        ++summary.other_messages[topic];
        continue;
      }
      const auto refuse = [&](const std::string& what, const std::string& problem) {
        ++summary.rejected[what + ": " + problem];
      };
      try {
        if (topic == kDatasetTopic) {
          const auto text = m.instantiate<std_msgs::String>();
          if (!text) {
            throw InputError(fmt::format("{}: {} is not a std_msgs/String message", path.string(), kDatasetTopic));
          }
          const CarriedDataset carried = parse_carried_dataset(text->data, path.string() + " (" + kDatasetTopic + ")");
          carried_origin = carried.time_origin_ns;
          carried_yaml = carried.dataset_yaml;
        } else if (topic == camera) {
          const auto image = checked_instance<sensor_msgs::Image>(m, path);
          const auto info = image ? nullptr : checked_instance<sensor_msgs::CameraInfo>(m, path);
          if (!image && !info) throw_damaged_message(path, m, index, kNotItsType);
          const ros::Time& stamp = image ? image->header.stamp : info->header.stamp;
          if (const std::string problem = stamp_problem(stamp, false); !problem.empty()) {
            refuse(topic, problem);
            continue;
          }
          image_ns.push_back(to_ns(stamp));
          if (image) images.push_back(image);
        } else if (topics.controller_topics) {
          const int k = topic == (*topics.controller_topics)[0] ? 0 : 1;
          const auto p = checked_instance<geometry_msgs::PoseStamped>(m, path);
          const auto pc = p ? nullptr : checked_instance<geometry_msgs::PoseWithCovarianceStamped>(m, path);
          if (!p && !pc) throw_damaged_message(path, m, index, kNotItsType);
          const ros::Time& stamp = p ? p->header.stamp : pc->header.stamp;
          const CheckedPose pose = checked_pose(p ? p->pose : pc->pose.pose);
          const std::string problem = stamp_problem(stamp, false);
          if (!problem.empty() || !pose.ok()) {
            refuse(topic, problem.empty() ? pose.problem : problem);
            continue;
          }
          samples[k].push_back({to_ns(stamp), pose.T});
        } else {
          const auto tf = checked_instance<tf2_msgs::TFMessage>(m, path);
          if (!tf) throw_damaged_message(path, m, index, kNotItsType);
          const bool is_static = topic == "/tf_static";
          for (const geometry_msgs::TransformStamped& t : tf->transforms) {
            const std::string edge = fmt::format("{} {} -> {}", topic, normalized_frame(t.header.frame_id),
                                                 normalized_frame(t.child_frame_id));
            // A static transform holds for all time: its stamp is not used.
            const std::string problem = stamp_problem(t.header.stamp, is_static);
            const CheckedPose pose = checked_pose(t.transform);
            if (!problem.empty() || !pose.ok()) {
              refuse(edge, problem.empty() ? pose.problem : problem);
              continue;
            }
            const StampedTransform st{to_ns(t.header.stamp), t.header.frame_id, t.child_frame_id, pose.T};
            try {
              if (is_static) tf_stream->add_static(st);
              else tf_stream->add_dynamic(st);
            } catch (const InputError& e) {
              throw InputError(fmt::format("{}: message {} on {} at {:.9f} s: {}", path.string(), index, topic,
                                           m.getTime().toSec(), e.what()));
            }
          }
          take_tf();
        }
      } catch (const ros::Exception& e) {
        throw_damaged_message(path, m, index, e.what());
      }
    }
  }
  if (tf_stream) {
    try {
      tf_stream->finish();
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", path.string(), e.what()));
    }
    take_tf();
    for (int k = 0; k < 2; ++k) {
      summary.tf_rejected[k] = tf_stream->rejected(k);
      summary.tf_paths[k] = tf_stream->path_text(k);
    }
    summary.tf_ignored = tf_stream->ignored();
  }
  for (int k = 0; k < 2; ++k) {
    if (!samples[k].empty()) continue;
    if (topics.controller_topics) {
      throw InputError(fmt::format("{}: topic {} has no usable messages{}", path.string(),
                                   (*topics.controller_topics)[k],
                                   summary.rejected.empty() ? "" : " (every one refused for its values)"));
    }
    std::string reasons;
    for (const auto& [reason, n] : summary.tf_rejected[k]) {
      reasons += fmt::format("{}{} {}", reasons.empty() ? "" : ", ", n, reason);
    }
    throw InputError(fmt::format("{}: no pose of {} in {} from tf (path {}; samples without a pose: {})", path.string(),
                                 topics.controller_frames[k], topics.world_frame, summary.tf_paths[k],
                                 reasons.empty() ? "none" : reasons));
  }
  // The origin: the one a camstick export carried, else the whole second of the first stamp.
  std::int64_t first = samples[0].front().ns;
  for (const auto& s : samples)
    for (const NsPose& p : s) first = std::min(first, p.ns);
  for (std::int64_t ns : image_ns) first = std::min(first, ns);
  const std::int64_t origin = carried_origin ? *carried_origin : first / 1000000000LL * 1000000000LL;
  summary.time_origin_ns = origin;

  Dataset d;
  for (int k = 0; k < 2; ++k) {
    std::stable_sort(samples[k].begin(), samples[k].end(),
                     [](const NsPose& a, const NsPose& b) { return a.ns < b.ns; });
    Trajectory& out = k == 0 ? d.controller_1 : d.controller_2;
    std::int64_t previous = 0;
    for (const NsPose& s : samples[k]) {
      if (!out.empty() && s.ns <= previous) {
        ++summary.repeated_or_older[k];
        continue;
      }
      previous = s.ns;
      out.push_back({static_cast<double>(s.ns - origin) * 1e-9, s.pose});
    }
    summary.samples[k] = static_cast<long>(out.size());
  }
  if (!png_directory.empty() && !images.empty()) std::filesystem::create_directories(png_directory);
  std::int64_t previous_image = 0;
  for (size_t i = 0; i < image_ns.size(); ++i) {
    if (!d.images.empty() && image_ns[i] <= previous_image) {
      ++summary.images_refused;  // images.csv needs strictly increasing stamps
      continue;
    }
    previous_image = image_ns[i];
    const ImageStamp stamp{static_cast<double>(image_ns[i] - origin) * 1e-9, fmt::format("{:06d}.png", i)};
    if (!png_directory.empty() && !images.empty()) {
      const cv::Mat mat = image_to_mat(*images[i], fmt::format("{}: {} message {}", path.string(), camera, i + 1));
      if (!cv::imwrite((png_directory / stamp.file).string(), mat)) {
        throw std::runtime_error((png_directory / stamp.file).string() + ": cannot write PNG");
      }
      ++summary.images_written;
    }
    d.images.push_back(stamp);
  }
  summary.images = static_cast<long>(d.images.size());
  if (!carried_yaml.empty()) {
    d.metadata = io::parse_metadata(carried_yaml, path.string() + " (" + kDatasetTopic + ")");
  } else {
    const auto rate = [](const Trajectory& t) {
      return t.size() > 1 ? static_cast<double>(t.size() - 1) / (t.back().t_s - t.front().t_s) : 0.0;
    };
    const double camera_hz =
        d.images.size() > 1 ? static_cast<double>(d.images.size() - 1) / (d.images.back().t_s - d.images.front().t_s)
                            : 0.0;
    const std::string source =
        topics.controller_topics
            ? fmt::format("topics {}, {}", (*topics.controller_topics)[0], (*topics.controller_topics)[1])
            : fmt::format("tf {}; {}", summary.tf_paths[0], summary.tf_paths[1]);
    // Times are s since time_origin_ns (the bag's first used stamp).
    d.metadata.source = "rosbag";
    d.metadata.time_origin_ns = origin;
    d.metadata.tracking_hz = rate(d.controller_1);
    d.metadata.camera_hz = camera_hz;
    d.metadata.provenance = {{"bag", path.string()}, {"controllers", source}, {"camera_topic", camera}};
  }
  return d;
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
