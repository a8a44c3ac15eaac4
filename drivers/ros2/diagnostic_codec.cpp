// CDR of diagnostic_msgs: DiagnosticArray, DiagnosticStatus, KeyValue (message_codec.h).
#include "drivers/ros2/message_codec.h"

namespace camstick::ros2 {

namespace {
// Smallest serialised elements: KeyValue = two bare string lengths; DiagnosticStatus =
// level byte, three string lengths and the values count.
constexpr std::size_t kMinKeyValueBytes = 8;
constexpr std::size_t kMinDiagnosticStatusBytes = 17;
}  // namespace

void decode(CdrReader& r, msg::KeyValue& v) {
  v.key = r.string("key");
  v.value = r.string("value");
}
void encode(CdrWriter& w, const msg::KeyValue& v) {
  w.string(v.key);
  w.string(v.value);
}

void decode(CdrReader& r, msg::DiagnosticStatus& v) {
  v.level = r.uint8("level");
  v.name = r.string("name");
  v.message = r.string("message");
  v.hardware_id = r.string("hardware_id");
  const std::uint32_t count = r.sequence_length("values", kMinKeyValueBytes);
  v.values.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    CdrReader::Scope s(r, "values", i);
    decode(r, v.values[i]);
  }
}
void encode(CdrWriter& w, const msg::DiagnosticStatus& v) {
  w.uint8(v.level);
  w.string(v.name);
  w.string(v.message);
  w.string(v.hardware_id);
  w.sequence_length(v.values.size());
  for (const msg::KeyValue& kv : v.values) encode(w, kv);
}

void decode(CdrReader& r, msg::DiagnosticArray& v) {
  {
    CdrReader::Scope s(r, "header");
    decode(r, v.header);
  }
  const std::uint32_t count = r.sequence_length("status", kMinDiagnosticStatusBytes);
  v.status.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    CdrReader::Scope s(r, "status", i);
    decode(r, v.status[i]);
  }
}
void encode(CdrWriter& w, const msg::DiagnosticArray& v) {
  encode(w, v.header);
  w.sequence_length(v.status.size());
  for (const msg::DiagnosticStatus& s : v.status) encode(w, s);
}

}  // namespace camstick::ros2
