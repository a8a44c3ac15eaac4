#include "drivers/ros2/message_codec.h"

#include "drivers/ros2/cdr_reader.h"
#include "drivers/ros2/cdr_writer.h"
#include "drivers/ros2/message_fields.h"

namespace camstick::ros2 {

namespace {

/// The fewest bytes a serialised T takes (strings and sequences as their bare length,
/// no padding): the bound a sequence count of T is checked against.
struct MinimumBytes {
  std::size_t total = 0;
  template <typename V>
  void operator()(std::string_view, const V& v) {
    if constexpr (ros2_message<V>) {
      fields(*this, v);
    } else if constexpr (std::is_same_v<V, std::string> || requires { v.resize(0); }) {
      total += 4;  // a string or sequence: its uint32 length
    } else if constexpr (requires { std::tuple_size<V>::value; }) {
      total += std::tuple_size<V>::value * sizeof(typename V::value_type);
    } else {
      total += sizeof(V);
    }
  }
};

template <typename T>
std::size_t minimum_bytes() {
  static const std::size_t bytes = [] {
    MinimumBytes m;
    const T empty{};
    fields(m, empty);
    return m.total;
  }();
  return bytes;
}

struct Decoder {
  CdrReader& r;

  void operator()(std::string_view name, bool& v) { v = r.boolean(name); }
  void operator()(std::string_view name, std::uint8_t& v) { v = r.uint8(name); }
  void operator()(std::string_view name, std::int32_t& v) { v = r.int32(name); }
  void operator()(std::string_view name, std::uint32_t& v) { v = r.uint32(name); }
  void operator()(std::string_view name, double& v) { v = r.float64(name); }
  void operator()(std::string_view name, std::string& v) { v = r.string(name); }
  template <std::size_t N>
  void operator()(std::string_view name, std::array<double, N>& v) {
    r.float64_array(name, v);
  }
  void operator()(std::string_view name, std::vector<double>& v) { v = r.float64_sequence(name); }
  void operator()(std::string_view name, std::vector<std::uint8_t>& v) { v = r.uint8_sequence(name); }
  template <ros2_message T>
  void operator()(std::string_view name, T& v) {
    CdrReader::Scope scope(r, name);
    fields(*this, v);
  }
  template <ros2_message T>
  void operator()(std::string_view name, std::vector<T>& v) {
    v.resize(r.sequence_length(name, minimum_bytes<T>()));
    for (std::size_t i = 0; i < v.size(); ++i) {
      CdrReader::Scope scope(r, name, static_cast<long>(i));
      fields(*this, v[i]);
    }
  }
};

struct Encoder {
  CdrWriter& w;

  void operator()(std::string_view, bool v) { w.boolean(v); }
  void operator()(std::string_view, std::uint8_t v) { w.uint8(v); }
  void operator()(std::string_view, std::int32_t v) { w.int32(v); }
  void operator()(std::string_view, std::uint32_t v) { w.uint32(v); }
  void operator()(std::string_view, double v) { w.float64(v); }
  void operator()(std::string_view, const std::string& v) { w.string(v); }
  template <std::size_t N>
  void operator()(std::string_view, const std::array<double, N>& v) {
    w.float64_array(v);
  }
  void operator()(std::string_view, const std::vector<double>& v) { w.float64_sequence(v); }
  void operator()(std::string_view, const std::vector<std::uint8_t>& v) { w.uint8_sequence(v); }
  template <ros2_message T>
  void operator()(std::string_view, const T& v) {
    fields(*this, v);
  }
  template <ros2_message T>
  void operator()(std::string_view, const std::vector<T>& v) {
    w.sequence_length(v.size());
    for (const T& element : v) fields(*this, element);
  }
};

}  // namespace

template <typename T>
T decode_cdr(std::span<const std::uint8_t> cdr, std::string_view where) {
  CdrReader reader(cdr, where);
  Decoder decoder{reader};
  T value;
  fields(decoder, value);
  return value;
}

template <typename T>
std::vector<std::uint8_t> encode_cdr(const T& value) {
  CdrWriter writer;
  Encoder encoder{writer};
  fields(encoder, value);
  return writer.take();
}

#define CAMSTICK_ROS2_CODEC(TYPE)                                                                      \
  template msg::TYPE decode_cdr<msg::TYPE>(std::span<const std::uint8_t> cdr, std::string_view where); \
  template std::vector<std::uint8_t> encode_cdr<msg::TYPE>(const msg::TYPE& value);
CAMSTICK_ROS2_CODEC(Time)
CAMSTICK_ROS2_CODEC(Header)
CAMSTICK_ROS2_CODEC(String)
CAMSTICK_ROS2_CODEC(Vector3)
CAMSTICK_ROS2_CODEC(Point)
CAMSTICK_ROS2_CODEC(Quaternion)
CAMSTICK_ROS2_CODEC(Pose)
CAMSTICK_ROS2_CODEC(PoseStamped)
CAMSTICK_ROS2_CODEC(PoseWithCovariance)
CAMSTICK_ROS2_CODEC(PoseWithCovarianceStamped)
CAMSTICK_ROS2_CODEC(Transform)
CAMSTICK_ROS2_CODEC(TransformStamped)
CAMSTICK_ROS2_CODEC(TFMessage)
CAMSTICK_ROS2_CODEC(Imu)
CAMSTICK_ROS2_CODEC(RegionOfInterest)
CAMSTICK_ROS2_CODEC(CameraInfo)
CAMSTICK_ROS2_CODEC(Image)
CAMSTICK_ROS2_CODEC(CompressedImage)
CAMSTICK_ROS2_CODEC(KeyValue)
CAMSTICK_ROS2_CODEC(DiagnosticStatus)
CAMSTICK_ROS2_CODEC(DiagnosticArray)
#undef CAMSTICK_ROS2_CODEC

}  // namespace camstick::ros2
