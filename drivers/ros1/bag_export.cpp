#include <fmt/format.h>
#include <geometry_msgs/PoseStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <opencv2/imgcodecs.hpp>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/system/interrupt.h"
#include "core/system/progress.h"
#include "drivers/ros1/bag.h"
#include "drivers/ros1/carried_dataset.h"
#include "drivers/ros1/conversions.h"
#include "drivers/ros1/image_conversion.h"

namespace camstick::drivers {
namespace {

/// The recording's origin when the dataset came from a recording, else 1 s: ROS time 0
/// is not a valid bag time, and simulated datasets start at t = 0.
std::int64_t origin_of(const Dataset& dataset) {
  return dataset.metadata.time_origin_ns != 0 ? dataset.metadata.time_origin_ns : 1000000000LL;
}

}  // namespace

void export_bag(const Dataset& dataset, const Trajectory& fused, const std::filesystem::path& out_bag) {
  const std::int64_t origin = origin_of(dataset);
  double first = 0.0;
  bool any = false;
  for (const Trajectory* t : {&dataset.controller_1, &dataset.controller_2}) {
    if (!t->empty() && (!any || t->front().t_s < first)) first = t->front().t_s, any = true;
  }
  if (!dataset.images.empty() && (!any || dataset.images.front().t_s < first)) first = dataset.images.front().t_s;
  if (origin + std::llround(first * 1e9) < 1) {
    throw InputError(fmt::format("{}: stamps before the ROS time origin (first {} s + origin {} ns)",
                                 dataset.directory.string(), first, origin));
  }
  // Written beside the target and renamed over it when whole; removed on an error or Ctrl-C.
  io::AtomicFileTarget target(out_bag);
  {
    rosbag::Bag bag;
    bag.open(target.path().string(), rosbag::bagmode::Write);
    // The first line carries the origin; the rest is dataset.yaml byte for byte.
    std_msgs::String carried;
    carried.data = format_carried_dataset(origin, dataset.metadata);
    bag.write(kCarriedDatasetTopic, stamp_at(first, origin), carried);
    const std::vector<PoseSample> stream = dataset.pose_stream();
    for (size_t i = 0; i < stream.size(); ++i) {
      const PoseSample& s = stream[i];
      if (i % 1024 == 0) {
        system::throw_if_interrupted();
        system::report_progress(static_cast<double>(i) / static_cast<double>(stream.size()));
      }
      const std::string frame = fmt::format("controller_{}", s.device);
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(transform_stamped_msg(s.T_W_H, s.t_s, origin, "world", frame));
      const ros::Time stamp = stamp_at(s.t_s, origin);
      bag.write("/tf", stamp, tf);
      bag.write(fmt::format("/camstick/{}/pose", frame), stamp, pose_stamped_msg(s.T_W_H, s.t_s, origin, "world"));
    }
    for (const StampedPose& p : fused) {
      bag.write("/camstick/camera_pose", stamp_at(p.t_s, origin), pose_stamped_msg(p.pose, p.t_s, origin, "world"));
    }
    for (const ImageStamp& image : dataset.images) {
      system::throw_if_interrupted();
      const ros::Time stamp = stamp_at(image.t_s, origin);
      sensor_msgs::CameraInfo info;
      info.header.stamp = stamp;
      info.header.frame_id = "camera";
      if (dataset.metadata.camera) {
        info.width = static_cast<std::uint32_t>(dataset.metadata.camera->width_px);
        info.height = static_cast<std::uint32_t>(dataset.metadata.camera->height_px);
      }
      bag.write("/camera/camera_info", stamp, info);
      const std::filesystem::path png = dataset.directory / "images" / image.file;
      if (!dataset.directory.empty() && std::filesystem::exists(png)) {
        const cv::Mat mat = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
        if (mat.empty()) throw InputError(png.string() + ": cannot read as an image (expected a PNG)");
        sensor_msgs::Image msg = mat_to_image(mat, png.string());
        msg.header = info.header;
        bag.write("/camera/image_raw", stamp, msg);
      }
    }
    bag.close();
  }
  target.commit();
}

bool is_exported_bag(const std::filesystem::path& path) {
  try {
    rosbag::Bag bag;
    bag.open(path.string(), rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{kCarriedDatasetTopic}));
    return view.size() > 0;
  } catch (const ros::Exception&) {
    return false;
  }
}

}  // namespace camstick::drivers
