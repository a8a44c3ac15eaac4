#include "drivers/ros2/decoded_message.h"

#include <string>
#include <utility>

#include "core/errors.h"
#include "drivers/ros2/message_codec.h"

namespace camstick::ros2 {

namespace {

template <std::size_t... I>
std::vector<std::string_view> names_of(std::index_sequence<I...>) {
  return {std::variant_alternative_t<I, DecodedMessage>::kTypeName...};
}

template <std::size_t I = 0>
DecodedMessage decode_alternative(std::string_view type_name, std::span<const std::uint8_t> cdr,
                                  std::string_view where) {
  if constexpr (I == std::variant_size_v<DecodedMessage>) {
    std::string known;
    for (std::string_view name : decodable_types()) known += (known.empty() ? "" : ", ") + std::string(name);
    throw InputError(std::string(where) + ": message type '" + std::string(type_name) +
                     "' is not one camstick decodes (expected one of " + known + ")");
  } else {
    using T = std::variant_alternative_t<I, DecodedMessage>;
    if (type_name == T::kTypeName) return decode_cdr<T>(cdr, where);
    return decode_alternative<I + 1>(type_name, cdr, where);
  }
}

}  // namespace

std::vector<std::string_view> decodable_types() {
  return names_of(std::make_index_sequence<std::variant_size_v<DecodedMessage>>{});
}

bool is_decodable_type(std::string_view type_name) {
  for (std::string_view name : decodable_types()) {
    if (name == type_name) return true;
  }
  return false;
}

DecodedMessage decode_message(std::string_view type_name, std::span<const std::uint8_t> cdr, std::string_view where) {
  return decode_alternative(type_name, cdr, where);
}

std::vector<std::uint8_t> encode_message(const DecodedMessage& message) {
  return std::visit([](const auto& m) { return encode_cdr(m); }, message);
}

std::string_view type_name_of(const DecodedMessage& message) {
  return std::visit([](const auto& m) -> std::string_view { return std::decay_t<decltype(m)>::kTypeName; }, message);
}

}  // namespace camstick::ros2
