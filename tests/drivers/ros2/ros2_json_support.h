#pragma once
// ROS 2 messages as JSON objects with the field names of their field lists
// (drivers/ros2/message_fields.h), the form the independent clients
// (tests/drivers/ros2/js) print from the .msg definitions, so that names and values
// compare exactly (doubles survive JSON both ways: shortest round-trip text).
#include <nlohmann/json.hpp>

#include "drivers/ros2/decoded_message.h"
#include "drivers/ros2/message_fields.h"

namespace camstick::ros2::testing {

using nlohmann::json;

template <typename V>
concept message_sequence = requires {
  typename V::value_type;
}
&&ros2_message<typename V::value_type>;

struct ToJson {
  json& out;

  template <typename V>
  static json value(const V& v) {
    if constexpr (ros2_message<V>) {
      json object = json::object();
      ToJson visitor{object};
      fields(visitor, v);
      return object;
    } else if constexpr (message_sequence<V>) {
      json array = json::array();
      for (const auto& element : v) array.push_back(value(element));
      return array;
    } else {
      return json(v);
    }
  }
  template <typename V>
  void operator()(std::string_view name, const V& v) {
    out[std::string(name)] = value(v);
  }
};

inline json to_json(const DecodedMessage& m) {
  return std::visit([](const auto& v) { return ToJson::value(v); }, m);
}

}  // namespace camstick::ros2::testing
