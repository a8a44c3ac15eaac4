// CDR of builtin_interfaces, std_msgs, geometry_msgs and tf2_msgs (message_codec.h).
#include "drivers/ros2/message_codec.h"

namespace camstick::ros2 {

namespace {
// The smallest serialised TransformStamped: stamp (8), two empty strings as bare
// lengths (4 + 4), seven float64 (56). A count beyond remaining / 72 cannot be real.
constexpr std::size_t kMinTransformStampedBytes = 72;
}  // namespace

void decode(CdrReader& r, msg::Time& v) {
  v.sec = r.int32("sec");
  v.nanosec = r.uint32("nanosec");
}
void encode(CdrWriter& w, const msg::Time& v) {
  w.int32(v.sec);
  w.uint32(v.nanosec);
}

void decode(CdrReader& r, msg::Header& v) {
  {
    CdrReader::Scope s(r, "stamp");
    decode(r, v.stamp);
  }
  v.frame_id = r.string("frame_id");
}
void encode(CdrWriter& w, const msg::Header& v) {
  encode(w, v.stamp);
  w.string(v.frame_id);
}

void decode(CdrReader& r, msg::Vector3& v) {
  v.x = r.float64("x");
  v.y = r.float64("y");
  v.z = r.float64("z");
}
void encode(CdrWriter& w, const msg::Vector3& v) {
  w.float64(v.x);
  w.float64(v.y);
  w.float64(v.z);
}

void decode(CdrReader& r, msg::Point& v) {
  v.x = r.float64("x");
  v.y = r.float64("y");
  v.z = r.float64("z");
}
void encode(CdrWriter& w, const msg::Point& v) {
  w.float64(v.x);
  w.float64(v.y);
  w.float64(v.z);
}

void decode(CdrReader& r, msg::Quaternion& v) {
  v.x = r.float64("x");
  v.y = r.float64("y");
  v.z = r.float64("z");
  v.w = r.float64("w");
}
void encode(CdrWriter& w, const msg::Quaternion& v) {
  w.float64(v.x);
  w.float64(v.y);
  w.float64(v.z);
  w.float64(v.w);
}

void decode(CdrReader& r, msg::Pose& v) {
  {
    CdrReader::Scope s(r, "position");
    decode(r, v.position);
  }
  CdrReader::Scope s(r, "orientation");
  decode(r, v.orientation);
}
void encode(CdrWriter& w, const msg::Pose& v) {
  encode(w, v.position);
  encode(w, v.orientation);
}

void decode(CdrReader& r, msg::PoseStamped& v) {
  {
    CdrReader::Scope s(r, "header");
    decode(r, v.header);
  }
  CdrReader::Scope s(r, "pose");
  decode(r, v.pose);
}
void encode(CdrWriter& w, const msg::PoseStamped& v) {
  encode(w, v.header);
  encode(w, v.pose);
}

void decode(CdrReader& r, msg::PoseWithCovariance& v) {
  {
    CdrReader::Scope s(r, "pose");
    decode(r, v.pose);
  }
  r.float64_array("covariance", v.covariance);
}
void encode(CdrWriter& w, const msg::PoseWithCovariance& v) {
  encode(w, v.pose);
  w.float64_array(v.covariance);
}

void decode(CdrReader& r, msg::PoseWithCovarianceStamped& v) {
  {
    CdrReader::Scope s(r, "header");
    decode(r, v.header);
  }
  CdrReader::Scope s(r, "pose");
  decode(r, v.pose);
}
void encode(CdrWriter& w, const msg::PoseWithCovarianceStamped& v) {
  encode(w, v.header);
  encode(w, v.pose);
}

void decode(CdrReader& r, msg::Transform& v) {
  {
    CdrReader::Scope s(r, "translation");
    decode(r, v.translation);
  }
  CdrReader::Scope s(r, "rotation");
  decode(r, v.rotation);
}
void encode(CdrWriter& w, const msg::Transform& v) {
  encode(w, v.translation);
  encode(w, v.rotation);
}

void decode(CdrReader& r, msg::TransformStamped& v) {
  {
    CdrReader::Scope s(r, "header");
    decode(r, v.header);
  }
  v.child_frame_id = r.string("child_frame_id");
  CdrReader::Scope s(r, "transform");
  decode(r, v.transform);
}
void encode(CdrWriter& w, const msg::TransformStamped& v) {
  encode(w, v.header);
  w.string(v.child_frame_id);
  encode(w, v.transform);
}

void decode(CdrReader& r, msg::TFMessage& v) {
  const std::uint32_t count = r.sequence_length("transforms", kMinTransformStampedBytes);
  v.transforms.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    CdrReader::Scope s(r, "transforms", i);
    decode(r, v.transforms[i]);
  }
}
void encode(CdrWriter& w, const msg::TFMessage& v) {
  w.sequence_length(v.transforms.size());
  for (const msg::TransformStamped& t : v.transforms) encode(w, t);
}

}  // namespace camstick::ros2
