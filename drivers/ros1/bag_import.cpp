#include <fmt/format.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <yaml-cpp/yaml.h>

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
#include "core/io/yaml_map.h"
#include "drivers/ros1/bag.h"
#include "drivers/ros1/bag_structure.h"
#include "drivers/ros1/conversions.h"
#include "drivers/ros1/image_conversion.h"
#include "drivers/ros1/message_bounds.h"

namespace camstick::drivers {
namespace {

constexpr const char* kDatasetTopic = "/camstick/dataset";

/// The message as M, or null when it is another type; its array lengths are checked
/// first (message_bounds.h), since roscpp would allocate whatever a damaged count says.
template <class M>
boost::shared_ptr<M> checked_instance(const rosbag::MessageInstance& m, const std::filesystem::path& bag) {
  if (!m.isType<M>()) return nullptr;
  std::vector<std::uint8_t> bytes(m.size());
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(out);
  check_message_array_lengths(m.getDataType(), bytes.data(), bytes.size(),
                              fmt::format("{}: {} message on {} at {} s", bag.string(), m.getDataType(), m.getTopic(),
                                          m.getTime().toSec()));
  auto message = boost::make_shared<M>();
  ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::deserialize(in, *message);
  return message;
}

std::string strip_slash(const std::string& frame) { return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame; }

struct NsPose {
  std::int64_t ns;
  Pose pose;
};

std::string list_topics(const std::map<std::string, std::string>& topics) {
  std::string out;
  for (const auto& [topic, type] : topics) out += fmt::format("{}{} [{}]", out.empty() ? "" : ", ", topic, type);
  return out.empty() ? "no topics" : out;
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
  if (topics.controller_topics) {
    for (const std::string& t : *topics.controller_topics) {
      require(t, {"geometry_msgs/PoseStamped", "geometry_msgs/PoseWithCovarianceStamped"});
      used.push_back(t);
    }
  } else {
    require("/tf", {"tf2_msgs/TFMessage"});
    used.push_back("/tf");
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
  std::set<std::string> frames_seen;
  std::optional<std::int64_t> carried_origin;
  std::string carried_yaml;
  {
    rosbag::View view(bag);
    for (const rosbag::MessageInstance& m : view) {
      const std::string& topic = m.getTopic();
      if (std::find(used.begin(), used.end(), topic) == used.end()) {
        ++summary.other_messages[topic];
        continue;
      }
      if (topic == kDatasetTopic) {
        const auto text = m.instantiate<std_msgs::String>();
        if (!text) throw InputError(fmt::format("{}: {} is not a std_msgs/String message", path.string(), kDatasetTopic));
        io::YamlMap carried = io::YamlMap::parse(text->data, path.string() + " (" + kDatasetTopic + ")");
        carried_origin = carried.integer("time_origin_ns", 0);
        carried_yaml = carried.string("dataset_yaml");
        carried.finish();
      } else if (topic == camera) {
        if (auto image = checked_instance<sensor_msgs::Image>(m, path)) {
          image_ns.push_back(to_ns(image->header.stamp));
          images.push_back(image);
        } else if (auto info = checked_instance<sensor_msgs::CameraInfo>(m, path)) {
          image_ns.push_back(to_ns(info->header.stamp));
        }
      } else if (topics.controller_topics) {
        const int k = topic == (*topics.controller_topics)[0] ? 0 : 1;
        if (auto p = m.instantiate<geometry_msgs::PoseStamped>()) {
          samples[k].push_back({to_ns(p->header.stamp), pose_from_msg(p->pose)});
        } else if (auto pc = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>()) {
          samples[k].push_back({to_ns(pc->header.stamp), pose_from_msg(pc->pose.pose)});
        }
      } else if (auto tf = checked_instance<tf2_msgs::TFMessage>(m, path)) {
        for (const geometry_msgs::TransformStamped& t : tf->transforms) {
          const std::string parent = strip_slash(t.header.frame_id), child = strip_slash(t.child_frame_id);
          if (frames_seen.size() < 64) frames_seen.insert(parent + " -> " + child);
          if (parent != topics.world_frame) continue;
          for (int k = 0; k < 2; ++k) {
            if (child == topics.controller_frames[k]) samples[k].push_back({to_ns(t.header.stamp), pose_from_msg(t.transform)});
          }
        }
      }
    }
  }
  for (int k = 0; k < 2; ++k) {
    if (!samples[k].empty()) continue;
    if (topics.controller_topics) {
      throw InputError(fmt::format("{}: topic {} has no messages", path.string(), (*topics.controller_topics)[k]));
    }
    std::string seen;
    for (const std::string& f : frames_seen) seen += (seen.empty() ? "" : ", ") + f;
    throw InputError(fmt::format("{}: no tf {} -> {} in /tf (frames in the bag: {})", path.string(), topics.world_frame,
                                 topics.controller_frames[k], seen.empty() ? "none" : seen));
  }
  // The origin: the one a camstick export carried, else the whole second of the first stamp.
  std::int64_t first = samples[0].front().ns;
  for (const auto& s : samples) for (const NsPose& p : s) first = std::min(first, p.ns);
  for (std::int64_t ns : image_ns) first = std::min(first, ns);
  const std::int64_t origin = carried_origin ? *carried_origin : first / 1000000000LL * 1000000000LL;
  summary.time_origin_ns = origin;

  Dataset d;
  for (int k = 0; k < 2; ++k) {
    std::stable_sort(samples[k].begin(), samples[k].end(), [](const NsPose& a, const NsPose& b) { return a.ns < b.ns; });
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
    const double camera_hz = d.images.size() > 1 ? static_cast<double>(d.images.size() - 1) /
                                                       (d.images.back().t_s - d.images.front().t_s)
                                                 : 0.0;
    const std::string source = topics.controller_topics
                                   ? fmt::format("topics {}, {}", (*topics.controller_topics)[0], (*topics.controller_topics)[1])
                                   : fmt::format("tf {} -> {}, {}", topics.world_frame, topics.controller_frames[0],
                                                 topics.controller_frames[1]);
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
                            const std::string& camera_source,
                            const std::string& command) {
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
