// The node's two files, each one struct with its one writer and reader: the configuration
// (NodeConfig::to_yaml / from_yaml, which the HIL writes and the node reads) and the
// summary node.yaml (NodeSummary::to_yaml / parse, which the node writes and the HIL reads).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/errors.h"
#include "drivers/live/node_config.h"
#include "drivers/live/node_summary.h"
#include "sim/scenario.h"

namespace camstick::drivers {
namespace {

NodeConfig read_back(const NodeConfig& c) { return NodeConfig::from_yaml(YAML::Load(c.to_yaml()), "node.yaml"); }

TEST(NodeConfigFile, WhatItWritesReadsBackTheSame) {
  NodeConfig c;
  c.input = NodeConfig::Input::kPoseWithCovariance;
  c.world_frame = "world_vive";
  c.controller_frames = {"controller_LHR_1", "controller_LHR_2"};
  c.controller_topics = {"/a/pose", "/b/pose"};
  c.imu_topics = {"", "/controller_2/imu"};  // one IMU topic: the other is "none"
  c.camera_topic = "/camera/image_raw";
  c.camera_kind = NodeConfig::CameraKind::kImage;
  c.calibration = "/tmp/handeye.yaml";
  c.filter = "imu-eskf";
  c.fusion = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml").fusion_options;
  c.fusion.history_size = 1234;
  c.time_offset_s = 0.0125;
  c.time_origin_s = 1700000000;
  c.camera_frame = "cam";
  c.output_topic = "/out";
  c.publish_tf = false;
  c.diagnostics_topic = "/diag";
  c.diagnostics_period_s = 0.5;
  c.out_dir = "/tmp/out";
  c.write_period_s = 2.0;
  c.input_wait_s = 1.5;
  c.merge_max_wait_s = 0.05;
  c.queue_size = 99;
  const NodeConfig b = read_back(c);
  EXPECT_EQ(b.input, c.input);
  EXPECT_EQ(b.world_frame, c.world_frame);
  EXPECT_EQ(b.controller_frames, c.controller_frames);
  EXPECT_EQ(b.controller_topics, c.controller_topics);
  EXPECT_EQ(b.imu_topics, c.imu_topics);
  EXPECT_EQ(b.imu_topic_count(), 1);
  EXPECT_EQ(b.camera_topic, c.camera_topic);
  EXPECT_EQ(b.camera_kind, c.camera_kind);
  EXPECT_EQ(b.calibration, c.calibration);
  EXPECT_EQ(b.filter, c.filter);
  EXPECT_EQ(b.fusion.history_size, 1234);
  EXPECT_EQ(b.fusion.timeout_s, c.fusion.timeout_s);
  EXPECT_EQ(b.fusion.controller_noise.translation_sigma_m, c.fusion.controller_noise.translation_sigma_m);
  // Angles are written in degrees: back to the last bit or one ulp off.
  EXPECT_NEAR(b.fusion.controller_noise.rotation_sigma_rad, c.fusion.controller_noise.rotation_sigma_rad,
              1e-15 * c.fusion.controller_noise.rotation_sigma_rad);
  EXPECT_EQ(b.fusion.paper_ukf.process_noise_per_s, c.fusion.paper_ukf.process_noise_per_s);
  EXPECT_EQ(b.fusion.eskf.gate_probability, c.fusion.eskf.gate_probability);
  EXPECT_EQ(b.time_offset_s, c.time_offset_s);
  EXPECT_EQ(b.time_origin_s, c.time_origin_s);
  EXPECT_EQ(b.camera_frame, c.camera_frame);
  EXPECT_EQ(b.output_topic, c.output_topic);
  EXPECT_EQ(b.publish_tf, c.publish_tf);
  EXPECT_EQ(b.diagnostics_topic, c.diagnostics_topic);
  EXPECT_EQ(b.diagnostics_period_s, c.diagnostics_period_s);
  EXPECT_EQ(b.out_dir, c.out_dir);
  EXPECT_EQ(b.write_period_s, c.write_period_s);
  EXPECT_EQ(b.input_wait_s, c.input_wait_s);
  EXPECT_EQ(b.merge_max_wait_s, c.merge_max_wait_s);
  EXPECT_EQ(b.queue_size, c.queue_size);
}

TEST(NodeConfigFile, TheDefaultsReadBackAsDefaults) {
  const NodeConfig defaults;
  const NodeConfig b = read_back(defaults);
  EXPECT_EQ(b.input, defaults.input);
  EXPECT_EQ(b.controller_frames, defaults.controller_frames);
  EXPECT_EQ(b.camera_topic, "");
  EXPECT_EQ(b.filter, defaults.filter);
  EXPECT_EQ(b.fusion.history_size, defaults.fusion.history_size);
  EXPECT_FALSE(b.time_origin_s.has_value());
  EXPECT_EQ(b.imu_topic_count(), 0);
}

NodeSummary example_summary() {
  NodeSummary s;
  s.filter = "eskf";
  s.tracker_error_model = "white";
  s.calibration = "/tmp/handeye.yaml";
  s.fusing = true;
  s.time_origin_ns = 1700000000000000000LL;
  s.cpus = {0, 1};
  s.samples_received[0] = 1000;
  s.samples_received[1] = 998;
  s.accepted = 1990;
  s.not_used = 1;
  s.rejected = 7;
  s.reinitializations = 1;
  s.divergences = 0;
  s.rejected_by_reason = {{"outlier", 5}, {"out_of_order", 2}, {"unconfirmed", 0}};
  s.estimates_valid = 990;
  s.estimates_invalid = 10;
  s.published = 990;
  s.images_received = 77;
  s.images_refused_not_increasing = 1;
  s.images_answered = 76;
  s.images_valid = 70;
  s.imu_received = 4000;
  s.imu_not_used = 3;
  s.merge_timed_out = 2;
  s.merge_misordered = 0;
  s.latency_max_ms = 1.234;
  s.latency = {990, 0.31, 0.72, 1.234};
  s.in_node = {990, 0.05, 0.12, 0.2};
  return s;
}

TEST(NodeSummaryFile, WhatItWritesParsesBackTheSame) {
  const NodeSummary s = example_summary();
  const NodeSummary b = NodeSummary::parse(s.to_yaml(), "node.yaml");
  EXPECT_EQ(b.to_yaml(), s.to_yaml());
  EXPECT_EQ(b.samples_received[1], 998);
  EXPECT_EQ(b.rejected_by_reason, s.rejected_by_reason);
  EXPECT_EQ(b.cpus, s.cpus);
  EXPECT_EQ(b.time_origin_ns, s.time_origin_ns);
  EXPECT_EQ(b.latency.count, 990);
  EXPECT_DOUBLE_EQ(b.latency.p99_ms, 0.72);
  EXPECT_DOUBLE_EQ(b.in_node.max_ms, 0.2);
  NodeSummary before_first = s;
  before_first.time_origin_ns.reset();
  EXPECT_FALSE(NodeSummary::parse(before_first.to_yaml(), "node.yaml").time_origin_ns.has_value());
}

TEST(NodeSummaryFile, AMissingOrUnknownKeyIsNamed) {
  const std::string text = example_summary().to_yaml();
  std::string unknown = text + "extra: 1\n";
  try {
    NodeSummary::parse(unknown, "node.yaml");
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("extra"), std::string::npos) << e.what();
  }
  const std::string missing = text.substr(0, text.find("merge_timed_out"));
  EXPECT_THROW(NodeSummary::parse(missing, "node.yaml"), InputError);
}

}  // namespace
}  // namespace camstick::drivers
