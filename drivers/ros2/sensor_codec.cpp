// CDR of sensor_msgs: Imu, CameraInfo (with RegionOfInterest), Image, CompressedImage
// (message_codec.h).
#include "drivers/ros2/message_codec.h"

namespace camstick::ros2 {

void decode(CdrReader& r, msg::Imu& v) {
  {
    CdrReader::Scope s(r, "header");
    decode(r, v.header);
  }
  {
    CdrReader::Scope s(r, "orientation");
    decode(r, v.orientation);
  }
  r.float64_array("orientation_covariance", v.orientation_covariance);
  {
    CdrReader::Scope s(r, "angular_velocity");
    decode(r, v.angular_velocity);
  }
  r.float64_array("angular_velocity_covariance", v.angular_velocity_covariance);
  {
    CdrReader::Scope s(r, "linear_acceleration");
    decode(r, v.linear_acceleration);
  }
  r.float64_array("linear_acceleration_covariance", v.linear_acceleration_covariance);
}
void encode(CdrWriter& w, const msg::Imu& v) {
  encode(w, v.header);
  encode(w, v.orientation);
  w.float64_array(v.orientation_covariance);
  encode(w, v.angular_velocity);
  w.float64_array(v.angular_velocity_covariance);
  encode(w, v.linear_acceleration);
  w.float64_array(v.linear_acceleration_covariance);
}

void decode(CdrReader& r, msg::RegionOfInterest& v) {
  v.x_offset = r.uint32("x_offset");
  v.y_offset = r.uint32("y_offset");
  v.height = r.uint32("height");
  v.width = r.uint32("width");
  v.do_rectify = r.boolean("do_rectify");
}
void encode(CdrWriter& w, const msg::RegionOfInterest& v) {
  w.uint32(v.x_offset);
  w.uint32(v.y_offset);
  w.uint32(v.height);
  w.uint32(v.width);
  w.boolean(v.do_rectify);
}

void decode(CdrReader& r, msg::CameraInfo& v) {
  {
    CdrReader::Scope s(r, "header");
    decode(r, v.header);
  }
  v.height = r.uint32("height");
  v.width = r.uint32("width");
  v.distortion_model = r.string("distortion_model");
  v.d = r.float64_sequence("d");
  r.float64_array("k", v.k);
  r.float64_array("r", v.r);
  r.float64_array("p", v.p);
  v.binning_x = r.uint32("binning_x");
  v.binning_y = r.uint32("binning_y");
  CdrReader::Scope s(r, "roi");
  decode(r, v.roi);
}
void encode(CdrWriter& w, const msg::CameraInfo& v) {
  encode(w, v.header);
  w.uint32(v.height);
  w.uint32(v.width);
  w.string(v.distortion_model);
  w.float64_sequence(v.d);
  w.float64_array(v.k);
  w.float64_array(v.r);
  w.float64_array(v.p);
  w.uint32(v.binning_x);
  w.uint32(v.binning_y);
  encode(w, v.roi);
}

void decode(CdrReader& r, msg::Image& v) {
  {
    CdrReader::Scope s(r, "header");
    decode(r, v.header);
  }
  v.height = r.uint32("height");
  v.width = r.uint32("width");
  v.encoding = r.string("encoding");
  v.is_bigendian = r.uint8("is_bigendian");
  v.step = r.uint32("step");
  v.data = r.uint8_sequence("data");
}
void encode(CdrWriter& w, const msg::Image& v) {
  encode(w, v.header);
  w.uint32(v.height);
  w.uint32(v.width);
  w.string(v.encoding);
  w.uint8(v.is_bigendian);
  w.uint32(v.step);
  w.uint8_sequence(v.data);
}

void decode(CdrReader& r, msg::CompressedImage& v) {
  {
    CdrReader::Scope s(r, "header");
    decode(r, v.header);
  }
  v.format = r.string("format");
  v.data = r.uint8_sequence("data");
}
void encode(CdrWriter& w, const msg::CompressedImage& v) {
  encode(w, v.header);
  w.string(v.format);
  w.uint8_sequence(v.data);
}

}  // namespace camstick::ros2
