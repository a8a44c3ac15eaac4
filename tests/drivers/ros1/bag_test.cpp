// Rosbag import and export through the real librosbag: a simulated dataset goes into a bag
// and back, exactly; images in every supported encoding come out as the pixels that went
// in; a bag without the expected topics is refused with the list of what it has.
#include "drivers/ros1/bag.h"

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "drivers/ros1/conversions.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/support/temp_dir.h"

namespace camstick::drivers {
namespace {

using camstick::testing::TempDir;

std::filesystem::path simulated_dataset(const std::filesystem::path& dir, double duration_s) {
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = duration_s;
  sim::write_dataset(sim::simulate(scenario, 1), scenario, dir);
  return dir;
}

void expect_same_trajectory(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(std::llround(a[k].t_s * 1e9), std::llround(b[k].t_s * 1e9)) << k;
    EXPECT_LT((a[k].pose.matrix() - b[k].pose.matrix()).cwiseAbs().maxCoeff(), 1e-9) << k;
  }
}

TEST(RosBag, DatasetToBagToDatasetIsExact) {
  TempDir tmp;
  const Dataset original = io::load_dataset(simulated_dataset(tmp.path() / "original", 3.0));
  export_bag(original, {}, tmp.path() / "run.bag");
  const BagImportSummary summary = import_bag(tmp.path() / "run.bag", tmp.path() / "imported", BagTopics{});
  const Dataset imported = io::load_dataset(tmp.path() / "imported");
  expect_same_trajectory(original.controller_1, imported.controller_1);
  expect_same_trajectory(original.controller_2, imported.controller_2);
  ASSERT_EQ(original.images.size(), imported.images.size());
  for (size_t k = 0; k < original.images.size(); ++k) {
    EXPECT_EQ(std::llround(original.images[k].t_s * 1e9), std::llround(imported.images[k].t_s * 1e9));
    EXPECT_EQ(original.images[k].file, imported.images[k].file);
  }
  EXPECT_EQ(io::format_metadata(original.metadata), io::format_metadata(imported.metadata));
  EXPECT_EQ(summary.camera_topic, "/camera/camera_info");
  EXPECT_EQ(summary.repeated_or_older[0] + summary.repeated_or_older[1], 0);
  // The pose topics carry the same samples as tf.
  BagTopics by_topic;
  by_topic.controller_topics = std::array<std::string, 2>{"/camstick/controller_1/pose", "/camstick/controller_2/pose"};
  BagImportSummary s2;
  const Dataset from_topics = read_bag(tmp.path() / "run.bag", by_topic, s2);
  expect_same_trajectory(original.controller_1, from_topics.controller_1);
  expect_same_trajectory(original.controller_2, from_topics.controller_2);
}

TEST(RosBag, ImagesInEachEncodingBecomeThePixelsThatWentIn) {
  TempDir tmp;
  const std::filesystem::path bag_path = tmp.path() / "images.bag";
  const std::int64_t t0 = 1765000000LL * 1000000000LL;
  const std::vector<std::string> encodings = {"mono8", "rgb8", "bgr8", "mono16"};
  {
    rosbag::Bag bag;
    bag.open(bag_path.string(), rosbag::bagmode::Write);
    for (int k = 0; k < 10; ++k) {
      tf2_msgs::TFMessage tf;
      for (int d = 1; d <= 2; ++d) {
        tf.transforms.push_back(transform_stamped_msg(Pose::Identity(), 0.01 * k, t0 + 250000000LL, "world",
                                                      "controller_" + std::to_string(d)));
      }
      bag.write("/tf", stamp_at(0.01 * k, t0 + 250000000LL), tf);
    }
    for (size_t i = 0; i < encodings.size(); ++i) {
      sensor_msgs::Image image;
      image.header.stamp = stamp_at(0.3 + 0.01 * i, t0);
      image.encoding = encodings[i];
      image.width = 4;
      image.height = 3;
      const int channels = encodings[i] == "mono8" ? 1 : encodings[i] == "mono16" ? 2 : 3;
      image.step = 4 * channels + 2;  // padded rows, as drivers may send
      image.data.resize(image.step * 3);
      for (size_t b = 0; b < image.data.size(); ++b) image.data[b] = static_cast<std::uint8_t>(b * 7 + i);
      bag.write("/camera/image_raw", image.header.stamp, image);
    }
  }
  BagImportSummary summary;
  const Dataset d = read_bag(bag_path, BagTopics{}, summary, tmp.path() / "png");
  ASSERT_EQ(d.images.size(), encodings.size());
  EXPECT_EQ(summary.images_written, 4);
  // The origin is the whole second of the first stamp: the images at 0.3 s come first.
  EXPECT_EQ(summary.time_origin_ns, t0);
  EXPECT_EQ(std::llround(d.controller_1.front().t_s * 1e9), 250000000LL);
  for (size_t i = 0; i < encodings.size(); ++i) {
    const cv::Mat png = cv::imread((tmp.path() / "png" / d.images[i].file).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(png.cols, 4);
    ASSERT_EQ(png.rows, 3);
    const int step = encodings[i] == "mono8" ? 6 : encodings[i] == "mono16" ? 10 : 14;
    const auto byte = [&](int r, int c) { return static_cast<std::uint8_t>((r * step + c) * 7 + static_cast<int>(i)); };
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        if (encodings[i] == "mono8") {
          EXPECT_EQ(png.at<std::uint8_t>(r, c), byte(r, c));
        } else if (encodings[i] == "mono16") {
          EXPECT_EQ(png.at<std::uint16_t>(r, c), byte(r, 2 * c) | (byte(r, 2 * c + 1) << 8));  // little-endian
        } else {
          const cv::Vec3b bgr = png.at<cv::Vec3b>(r, c);
          const bool rgb = encodings[i] == "rgb8";
          EXPECT_EQ(bgr[0], byte(r, 3 * c + (rgb ? 2 : 0)));
          EXPECT_EQ(bgr[1], byte(r, 3 * c + 1));
          EXPECT_EQ(bgr[2], byte(r, 3 * c + (rgb ? 0 : 2)));
        }
      }
    }
  }
}

TEST(RosBag, UnknownEncodingIsAnInputError) {
  TempDir tmp;
  const std::filesystem::path bag_path = tmp.path() / "yuv.bag";
  {
    rosbag::Bag bag;
    bag.open(bag_path.string(), rosbag::bagmode::Write);
    tf2_msgs::TFMessage tf;
    for (int d = 1; d <= 2; ++d)
      tf.transforms.push_back(
          transform_stamped_msg(Pose::Identity(), 1.0, 0, "world", "controller_" + std::to_string(d)));
    bag.write("/tf", stamp_at(1.0, 0), tf);
    sensor_msgs::Image image;
    image.header.stamp = stamp_at(1.0, 0);
    image.encoding = "yuv422";
    image.width = image.height = 2;
    image.step = 4;
    image.data.resize(8);
    bag.write("/camera/image_raw", image.header.stamp, image);
  }
  BagImportSummary summary;
  try {
    read_bag(bag_path, BagTopics{}, summary, tmp.path() / "png");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("yuv422"), std::string::npos) << e.what();
  }
}

TEST(RosBag, MissingTopicsAreListed) {
  TempDir tmp;
  const std::filesystem::path bag_path = tmp.path() / "other.bag";
  {
    rosbag::Bag bag;
    bag.open(bag_path.string(), rosbag::bagmode::Write);
    std_msgs::String s;
    s.data = "hello";
    bag.write("/chatter", ros::Time(5, 0), s);
  }
  BagImportSummary summary;
  try {
    read_bag(bag_path, BagTopics{}, summary);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no topic /tf"), std::string::npos) << what;
    EXPECT_NE(what.find("/chatter [std_msgs/String]"), std::string::npos) << what;
  }
  // tf present but not the named frames: the frames it has are listed.
  {
    rosbag::Bag bag;
    bag.open(bag_path.string(), rosbag::bagmode::Write);
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(transform_stamped_msg(Pose::Identity(), 1.0, 0, "world", "controller_LHR_1234"));
    bag.write("/tf", stamp_at(1.0, 0), tf);
  }
  try {
    read_bag(bag_path, BagTopics{}, summary);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world -> controller_LHR_1234"), std::string::npos) << e.what();
  }
}

TEST(RosBag, NotABagIsAnInputError) {
  TempDir tmp;
  std::ofstream(tmp.path() / "text.bag") << "not a bag\n";
  BagImportSummary summary;
  try {
    read_bag(tmp.path() / "text.bag", BagTopics{}, summary);
    FAIL() << "a text file read as a bag";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("text.bag: not a rosbag 2.0 file"), std::string::npos) << e.what();
  }
}

// A damaged length (the fuzzer's finding: librosbag allocated 2.3 GB for it) and a bag
// cut short are refused by the structure check with the byte of the damaged record.
TEST(RosBag, DamagedLengthsAreRefusedBeforeLibrosbagReadsThem) {
  TempDir tmp;
  const auto seed = std::filesystem::path(CAMSTICK_SOURCE_DIR) / "tests/fuzz/corpus/rosbag/two_controllers.bag";
  const std::string good = io::read_file(seed);
  BagImportSummary summary;
  EXPECT_EQ(read_bag(seed, BagTopics{}, summary).controller_1.size(), 2u);
  // The first record's header length (bytes 13..16) made huge.
  std::string huge = good;
  huge[16] = '\x7f';
  io::write_file_atomically(tmp.path() / "huge.bag", huge);
  // The file cut in the middle of its last record.
  io::write_file_atomically(tmp.path() / "cut.bag", good.substr(0, good.size() - 10));
  // A field of a connection record's data (a header librosbag parses) made longer than
  // the record: "type=" is only there, its length the 4 bytes before it.
  const std::size_t type = good.find("type=");
  ASSERT_NE(type, std::string::npos);
  std::string field = good;
  field[type - 1] = '\x7f';
  io::write_file_atomically(tmp.path() / "field.bag", field);
  for (const char* name : {"huge.bag", "cut.bag", "field.bag"}) {
    try {
      read_bag(tmp.path() / name, BagTopics{}, summary);
      FAIL() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(name) + ": byte "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("the file is damaged"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace camstick::drivers
