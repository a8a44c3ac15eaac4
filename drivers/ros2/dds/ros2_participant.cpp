#include "drivers/ros2/dds/ros2_participant.h"

#include <dds/ddsi/ddsi_serdata.h>
#include <fmt/format.h>

#include <array>
#include <stdexcept>

#include "drivers/ros2/dds/cdr_sertype.h"

namespace camstick::ros2::dds {
namespace {

std::string dds_error(dds_return_t code) { return dds_strretcode(code); }

dds_entity_t checked(dds_entity_t entity, const std::string& what) {
  if (entity < 0) throw std::runtime_error(fmt::format("Cyclone DDS: {}: {}", what, dds_error(entity)));
  return entity;
}

/// rmw_cyclonedds_cpp's reader and writer QoS for a ROS 2 profile.
dds_qos_t* qos_of(const QosProfile& profile) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_writer_data_lifecycle(qos, false);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, profile.depth);
  if (profile.reliable) dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_INFINITY);
  else dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  if (profile.transient_local) {
    // Cyclone keeps the historical data by the durability service's history.
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, profile.depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  }
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  return qos;
}

dds_entity_t create_topic(const Participant& participant, const std::string& topic, std::string_view ros_type,
                          struct ddsi_sertype** type) {
  *type = make_cdr_sertype(dds_type_name(ros_type));
  // The sertype is handed over: on return *type is the one the topic uses (an equal one
  // registered before, or this one).
  return checked(dds_create_topic_sertype(participant.handle(), topic.c_str(), type, nullptr, nullptr, nullptr),
                 "creating topic " + topic);
}

}  // namespace

Participant::Participant(int domain_id) : domain_id_(domain_id) {
  dds_qos_t* qos = dds_create_qos();
  const std::string user_data = "enclave=/;";
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  handle_ = dds_create_participant(static_cast<dds_domainid_t>(domain_id), qos, nullptr);
  dds_delete_qos(qos);
  checked(handle_, fmt::format("creating a participant in domain {} (check CYCLONEDDS_URI)", domain_id));
}

Participant::~Participant() {
  if (handle_ > 0) dds_delete(handle_);
}

CdrWriter::CdrWriter(const Participant& participant, std::string_view ros_topic, std::string_view ros_type,
                     const QosProfile& profile)
    : topic_name_(dds_topic_name(ros_topic)) {
  topic_ = create_topic(participant, topic_name_, ros_type, &type_);
  dds_qos_t* qos = qos_of(profile);
  writer_ = dds_create_writer(participant.handle(), topic_, qos, nullptr);
  dds_delete_qos(qos);
  checked(writer_, "creating a writer of " + topic_name_);
}

CdrWriter::~CdrWriter() {
  if (writer_ > 0) dds_delete(writer_);
  if (topic_ > 0) dds_delete(topic_);
}

void CdrWriter::write(std::span<const std::uint8_t> cdr) {
  struct ddsi_serdata* serdata = make_cdr_serdata(type_, cdr);
  if (serdata == nullptr) throw std::bad_alloc();
  const dds_return_t rc = dds_writecdr(writer_, serdata);  // takes the reference
  if (rc < 0) throw std::runtime_error(fmt::format("Cyclone DDS: writing {}: {}", topic_name_, dds_error(rc)));
}

int CdrWriter::matched_readers() const {
  dds_publication_matched_status_t status{};
  dds_get_publication_matched_status(writer_, &status);
  return static_cast<int>(status.current_count);
}

CdrReader::CdrReader(const Participant& participant, std::string_view ros_topic, std::string_view ros_type,
                     const QosProfile& profile)
    : topic_name_(dds_topic_name(ros_topic)) {
  struct ddsi_sertype* type = nullptr;
  topic_ = create_topic(participant, topic_name_, ros_type, &type);
  dds_qos_t* qos = qos_of(profile);
  // Nothing the participant writes is its own input (the node's /tf output on its /tf reader).
  dds_qset_ignorelocal(qos, DDS_IGNORELOCAL_PARTICIPANT);
  reader_ = dds_create_reader(participant.handle(), topic_, qos, nullptr);
  dds_delete_qos(qos);
  checked(reader_, "creating a reader of " + topic_name_);
}

CdrReader::~CdrReader() {
  if (reader_ > 0) dds_delete(reader_);
  if (topic_ > 0) dds_delete(topic_);
}

int CdrReader::take(const std::function<void(std::span<const std::uint8_t>)>& on_sample) {
  constexpr int kBatch = 64;
  int total = 0;
  for (;;) {
    std::array<struct ddsi_serdata*, kBatch> samples{};
    std::array<dds_sample_info_t, kBatch> infos{};
    const dds_return_t n = dds_takecdr(reader_, samples.data(), kBatch, infos.data(), DDS_ANY_STATE);
    if (n < 0) throw std::runtime_error(fmt::format("Cyclone DDS: taking from {}: {}", topic_name_, dds_error(n)));
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        const std::vector<std::uint8_t> bytes = serdata_bytes(samples[i]);
        ++total;
        try {
          on_sample(bytes);
        } catch (...) {
          for (int j = i; j < n; ++j) ddsi_serdata_unref(samples[j]);
          throw;
        }
      }
      ddsi_serdata_unref(samples[i]);
    }
    if (n < kBatch) return total;
  }
}

int CdrReader::matched_writers() const {
  dds_subscription_matched_status_t status{};
  dds_get_subscription_matched_status(reader_, &status);
  return static_cast<int>(status.current_count);
}

ReaderWaitSet::ReaderWaitSet(const Participant& participant)
    : waitset_(checked(dds_create_waitset(participant.handle()), "creating a waitset")) {}

ReaderWaitSet::~ReaderWaitSet() {
  for (const dds_entity_t c : conditions_) dds_delete(c);
  dds_delete(waitset_);
}

void ReaderWaitSet::attach(const CdrReader& reader) {
  const dds_entity_t condition =
      checked(dds_create_readcondition(reader.handle(), DDS_ANY_STATE), "creating a read condition");
  conditions_.push_back(condition);
  checked(dds_waitset_attach(waitset_, condition, condition), "attaching a read condition");
}

void ReaderWaitSet::wait(double timeout_s) {
  dds_waitset_wait(waitset_, nullptr, 0, static_cast<dds_duration_t>(timeout_s * 1e9));
}

}  // namespace camstick::ros2::dds
