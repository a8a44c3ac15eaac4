// libFuzzer harness: the CDR decoders (drivers/ros2/decoded_message.h). The first byte
// picks the message type, the rest is the CDR message. What decodes must re-encode to
// bytes that decode to the same encoding again (a decoder and encoder that disagree
// would corrupt an export).
#include <cstdio>
#include <cstdlib>

#include "drivers/ros2/decoded_message.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::vector<std::string_view> types = camstick::ros2::decodable_types();
  const std::string_view type = types[data[0] % types.size()];
  return camstick::fuzz::run_one(data + 1, size - 1, [&](const std::string& text) {
    const std::span<const std::uint8_t> cdr(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    const camstick::ros2::DecodedMessage m = camstick::ros2::decode_message(type, cdr, "fuzz");
    const std::vector<std::uint8_t> once = camstick::ros2::encode_message(m);
    const std::vector<std::uint8_t> twice =
        camstick::ros2::encode_message(camstick::ros2::decode_message(type, once, "fuzz"));
    if (once != twice) {
      std::fprintf(stderr, "fuzz finding: %.*s does not re-encode to itself\n", static_cast<int>(type.size()),
                   type.data());
      std::abort();
    }
  });
}
