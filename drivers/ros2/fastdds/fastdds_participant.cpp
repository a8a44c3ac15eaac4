#include "drivers/ros2/fastdds/fastdds_participant.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>
#include <ros2_messagesPubSubTypes.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "drivers/ros2/fastdds/generated_conversions.h"
#include "drivers/ros2/ros2_names.h"

namespace camstick::ros2::fastdds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

/// The generated type and its PubSubType of each message type.
template <typename M>
struct Generated;
template <>
struct Generated<msg::TFMessage> {
  using Type = gen::tm::TFMessage_;
  using PubSub = gen::tm::TFMessage_PubSubType;
};
template <>
struct Generated<msg::Imu> {
  using Type = gen::sn::Imu_;
  using PubSub = gen::sn::Imu_PubSubType;
};
template <>
struct Generated<msg::CameraInfo> {
  using Type = gen::sn::CameraInfo_;
  using PubSub = gen::sn::CameraInfo_PubSubType;
};
template <>
struct Generated<msg::PoseStamped> {
  using Type = gen::gm::PoseStamped_;
  using PubSub = gen::gm::PoseStamped_PubSubType;
};
template <>
struct Generated<msg::PoseWithCovarianceStamped> {
  using Type = gen::gm::PoseWithCovarianceStamped_;
  using PubSub = gen::gm::PoseWithCovarianceStamped_PubSubType;
};
template <>
struct Generated<msg::DiagnosticArray> {
  using Type = gen::dm::DiagnosticArray_;
  using PubSub = gen::dm::DiagnosticArray_PubSubType;
};

std::string locator_text(const rtps::Locator_t& locator) {
  std::ostringstream text;
  text << locator;
  return text.str();
}

template <typename Qos>
void apply(const QosProfile& profile, Qos& qos) {
  qos.reliability().kind = profile.reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind =
      profile.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = profile.depth;
  qos.data_sharing().off();
}

}  // namespace

struct Participant::Impl : fdds::DomainParticipantListener {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  std::mutex mutex;
  std::map<std::string, fdds::Topic*> topics;
  std::map<std::string, DiscoveredParticipant> discovered;

  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    DiscoveredParticipant p;
    std::ostringstream guid;
    guid << info.info.m_guid.guidPrefix;
    p.guid_prefix = guid.str();
    for (const rtps::RemoteLocatorList* list : {&info.info.metatraffic_locators, &info.info.default_locators}) {
      for (const rtps::Locator_t& l : list->unicast) p.unicast_locators.push_back(locator_text(l));
      for (const rtps::Locator_t& l : list->multicast) p.multicast_locators.push_back(locator_text(l));
    }
    std::lock_guard<std::mutex> lock(mutex);
    discovered[p.guid_prefix] = p;
  }

  /// The topic of `dds_name` with the type of `type` (registered once per participant).
  fdds::Topic* topic(const std::string& dds_name, fdds::TypeSupport type) {
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = topics.find(dds_name); it != topics.end()) return it->second;
    type.register_type(participant);
    fdds::Topic* t = participant->create_topic(dds_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw std::runtime_error("Fast DDS: creating topic " + dds_name + " failed");
    topics[dds_name] = t;
    return t;
  }
};

Participant::Participant(int domain_id) : impl_(std::make_unique<Impl>()) {
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name("camstick_fastdds");
  // The loopback only: no shared memory or default UDP transport, the one UDPv4 transport
  // on 127.0.0.1 (so every locator is there), multicast avoided, discovery by unicast to
  // 127.0.0.1 (participant ids 0..29 on that host).
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  udp->maxInitialPeersRange = 30;
  qos.transport().user_transports.push_back(udp);
  rtps::Locator_t peer;
  peer.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  qos.wire_protocol().builtin.avoid_builtin_multicast = true;
  const std::string user_data = "enclave=/;";
  qos.user_data().data_vec(std::vector<rtps::octet>(user_data.begin(), user_data.end()));
  impl_->participant = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(domain_id), qos, impl_.get(), fdds::StatusMask::none());
  if (impl_->participant == nullptr) {
    throw std::runtime_error(fmt::format("Fast DDS: creating a participant in domain {} failed", domain_id));
  }
  impl_->publisher = impl_->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (impl_->publisher == nullptr || impl_->subscriber == nullptr) {
    throw std::runtime_error("Fast DDS: creating a publisher or subscriber failed");
  }
}

Participant::~Participant() {
  if (impl_->participant == nullptr) return;
  impl_->participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
}

std::vector<DiscoveredParticipant> Participant::discovered() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<DiscoveredParticipant> out;
  for (const auto& [guid, p] : impl_->discovered) out.push_back(p);
  return out;
}

template <typename M>
struct Publisher<M>::Impl {
  Participant::Impl* participant = nullptr;
  fdds::DataWriter* writer = nullptr;
};

template <typename M>
Publisher<M>::Publisher(Participant& participant, std::string_view ros_topic, const QosProfile& profile)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = &participant.impl();
  fdds::Topic* topic =
      impl_->participant->topic(dds_topic_name(ros_topic), fdds::TypeSupport(new typename Generated<M>::PubSub()));
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  apply(profile, qos);
  // A sample a reader missed while its side of the match was not complete is resent at
  // the next heartbeat: every 100 ms instead of Fast DDS's 3 s.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
  impl_->writer = impl_->participant->publisher->create_datawriter(topic, qos);
  if (impl_->writer == nullptr) throw std::runtime_error("Fast DDS: creating a writer of " + std::string(ros_topic));
}

template <typename M>
Publisher<M>::~Publisher() {
  if (impl_->writer != nullptr) impl_->participant->publisher->delete_datawriter(impl_->writer);
}

template <typename M>
void Publisher<M>::publish(const M& message) {
  typename Generated<M>::Type sample = to_dds(message);
  if (!impl_->writer->write(&sample)) throw std::runtime_error("Fast DDS: a write failed");
}

template <typename M>
int Publisher<M>::matched() const {
  fdds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return status.current_count;
}

template <typename M>
struct Subscription<M>::Impl : fdds::DataReaderListener {
  Participant::Impl* participant = nullptr;
  fdds::DataReader* reader = nullptr;
  std::function<void(const M&)> on_message;

  void on_data_available(fdds::DataReader* r) override {
    typename Generated<M>::Type sample;
    fdds::SampleInfo info;
    while (r->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_message(from_dds(sample));
    }
  }
};

template <typename M>
Subscription<M>::Subscription(Participant& participant, std::string_view ros_topic, const QosProfile& profile,
                              std::function<void(const M&)> on_message)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = &participant.impl();
  impl_->on_message = std::move(on_message);
  fdds::Topic* topic =
      impl_->participant->topic(dds_topic_name(ros_topic), fdds::TypeSupport(new typename Generated<M>::PubSub()));
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  apply(profile, qos);
  impl_->reader = impl_->participant->subscriber->create_datareader(topic, qos, impl_.get());
  if (impl_->reader == nullptr) throw std::runtime_error("Fast DDS: creating a reader of " + std::string(ros_topic));
}

template <typename M>
Subscription<M>::~Subscription() {
  if (impl_->reader != nullptr) {
    impl_->reader->set_listener(nullptr);
    impl_->participant->subscriber->delete_datareader(impl_->reader);
  }
}

template <typename M>
int Subscription<M>::matched() const {
  fdds::SubscriptionMatchedStatus status;
  impl_->reader->get_subscription_matched_status(status);
  return status.current_count;
}

#define CAMSTICK_FASTDDS_TYPE(M) \
  template class Publisher<M>;   \
  template class Subscription<M>;
CAMSTICK_FASTDDS_TYPE(msg::TFMessage)
CAMSTICK_FASTDDS_TYPE(msg::Imu)
CAMSTICK_FASTDDS_TYPE(msg::CameraInfo)
CAMSTICK_FASTDDS_TYPE(msg::PoseStamped)
CAMSTICK_FASTDDS_TYPE(msg::PoseWithCovarianceStamped)
CAMSTICK_FASTDDS_TYPE(msg::DiagnosticArray)
#undef CAMSTICK_FASTDDS_TYPE

}  // namespace camstick::ros2::fastdds
