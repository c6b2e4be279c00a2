#include "acs/bus/participant.hpp"

#include <algorithm>
#include <thread>

#include <unistd.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "acsPubSubTypes.h"

namespace acs::bus {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

constexpr const char* kLoopback = "127.0.0.1";
constexpr std::size_t kInboxDepth = 16;

Duration_t heartbeatPeriod() { return {0, 5000000}; }

dds::TypeSupport typeOf(TopicId topic) {
  switch (topic) {
#define ACS_TOPIC_TYPE(id, name, type, ...) \
  case TopicId::id:                         \
    return dds::TypeSupport(new type##PubSubType());
    ACS_TOPICS(ACS_TOPIC_TYPE)
#undef ACS_TOPIC_TYPE
  }
  return {};
}

template <class Qos>
void applyCommon(Qos& qos, const TopicQos& t) {
  qos.reliability().kind =
      t.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind =
      t.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = t.depth;
  // Data sharing off: with it on, Fast DDS 2.9 lost first samples and aborted on peer kill.
  qos.data_sharing().off();
}

eprosima::fastrtps::rtps::Locator_t udpLocator(const std::string& address) {
  eprosima::fastrtps::rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(l, address);
  return l;
}

// Named with its process and host, so that a message about a peer says which one it is.
std::string participantName(const std::string& name) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return name + " (pid " + std::to_string(getpid()) + " on " + host + ")";
}

dds::DomainParticipantQos participantQos(const BusOptions& o) {
  dds::DomainParticipantQos qos;
  qos.name(participantName(o.name));
  // UDP only, on the chosen interfaces (loopback by default): no shared memory, no
  // multicast out of every interface.
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  const std::vector<std::string> interfaces =
      o.interfaces.empty() ? std::vector<std::string>{kLoopback} : o.interfaces;
  udp->interfaceWhiteList = interfaces;
  qos.transport().user_transports.push_back(udp);
  auto& builtin = qos.wire_protocol().builtin;
  builtin.avoid_builtin_multicast = true;
  builtin.metatrafficMulticastLocatorList.clear();
  for (const std::string& peer : o.peers.empty() ? std::vector<std::string>{kLoopback} : o.peers) {
    builtin.initialPeersList.push_back(udpLocator(peer));
  }
  // A dead peer is noticed in about 2 s instead of the default 20 s.
  builtin.discovery_config.leaseDuration = Duration_t(2, 0);
  builtin.discovery_config.leaseDuration_announcementperiod = Duration_t(0, 500000000);
  builtin.discovery_config.initial_announcements.count = 5;
  builtin.discovery_config.initial_announcements.period = Duration_t(0, 20000000);
  return qos;
}

}  // namespace

Participant::Participant(const BusOptions& options)
    : domain_(options.domain), baseline_(options.baseline) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(options.domain, participantQos(options), &roster_,
                                             dds::StatusMask::none());
  if (participant_ == nullptr) {
    error_ = "cannot create a DDS participant on domain " + std::to_string(options.domain);
    return;
  }
  roster_.setSelf(participant_->guid().guidPrefix);
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    error_ = "cannot create a DDS publisher or subscriber";
    factory->delete_participant(participant_);
    participant_ = nullptr;
  }
}

Participant::~Participant() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

dds::Topic* Participant::topic(TopicId id) {
  dds::Topic*& t = topics_[static_cast<int>(id)];
  if (t == nullptr) {
    dds::TypeSupport type = typeOf(id);
    type.register_type(participant_);
    t = participant_->create_topic(topicName(id), type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) {
      error_ = std::string("cannot create topic ") + topicName(id);
    }
  }
  return t;
}

dds::DataWriter* Participant::writer(TopicId id) {
  dds::Topic* t = topic(id);
  if (t == nullptr) {
    return nullptr;
  }
  dds::DataWriterQos qos = publisher_->get_default_datawriter_qos();
  applyCommon(qos, acs::bus::topic(id).qos);
  // Frequent heartbeats and no response delays: a lost sample is repaired in milliseconds,
  // not the default 3 s (heartbeats only go out while a sample is unacknowledged).
  qos.reliable_writer_qos().times.heartbeatPeriod = heartbeatPeriod();
  qos.reliable_writer_qos().times.nackResponseDelay = Duration_t(0, 0);
  qos.reliable_writer_qos().times.initialHeartbeatDelay = Duration_t(0, 0);
  if (!baseline_) {
    // No timer per sample: NACKs of a sample just sent are ignored for one heartbeat period
    // (the default, none, woke Fast DDS's event thread after every write), and heartbeats
    // go out on their period only, not after every sample once the history is full (each
    // one drew an ACKNACK, sent from the reader's event thread). In lockstep a lost sample
    // was repaired on the periodic heartbeat anyway: no next sample comes to carry one.
    qos.reliable_writer_qos().times.nackSupressionDuration = heartbeatPeriod();
    qos.reliable_writer_qos().disable_heartbeat_piggyback = true;
  }
  // Telemetry goes out from Fast DDS's own thread, so it never delays the next torque.
  qos.publish_mode().kind =
      id == TopicId::Telemetry ? dds::ASYNCHRONOUS_PUBLISH_MODE : dds::SYNCHRONOUS_PUBLISH_MODE;
  dds::DataWriter* w = publisher_->create_datawriter(t, qos);
  if (w == nullptr) {
    error_ = std::string("cannot create a writer on ") + topicName(id);
  }
  return w;
}

dds::DataReader* Participant::reader(TopicId id, dds::DataReaderListener* listener) {
  dds::Topic* t = topic(id);
  if (t == nullptr) {
    return nullptr;
  }
  dds::DataReaderQos qos = subscriber_->get_default_datareader_qos();
  applyCommon(qos, acs::bus::topic(id).qos);
  qos.reliable_reader_qos().times.heartbeatResponseDelay = Duration_t(0, 0);
  // Ask for a transient-local history (the target in force) as soon as a writer matches.
  qos.reliable_reader_qos().times.initialAcknackDelay = Duration_t(0, 0);
  // Samples are taken as they arrive, into an Inbox (in the baseline, polled for), which
  // holds at least 16 of every topic (the FSW keeps the newest target of each sender, so two
  // senders' targets must both reach it although the topic keeps one), and as many as the
  // topic keeps: a burst of 32 commands must all reach the FSW's queue between two steps.
  const std::size_t depth = std::max<std::size_t>(kInboxDepth, acs::bus::topic(id).qos.depth);
  auto inbox =
      baseline_ || listener != nullptr ? nullptr : std::make_unique<Inbox>(typeOf(id), depth);
  if (inbox) {
    listener = inbox.get();
  }
  dds::DataReader* r = subscriber_->create_datareader(
      t, qos, listener,
      listener != nullptr ? dds::StatusMask::data_available() : dds::StatusMask::none());
  if (r == nullptr) {
    error_ = std::string("cannot create a reader on ") + topicName(id);
    return nullptr;
  }
  if (inbox) {
    inboxes_.push_back(std::move(inbox));
  }
  return r;
}

namespace {
template <class Poll>
bool pollUntil(Seconds timeout, Poll poll) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!poll()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return true;
}
}  // namespace

bool waitForMatch(dds::DataWriter* writer, Seconds timeout) {
  return pollUntil(timeout, [writer] {
    dds::PublicationMatchedStatus s;
    writer->get_publication_matched_status(s);
    return s.current_count > 0;
  });
}

bool waitForMatch(dds::DataReader* reader, Seconds timeout) {
  return pollUntil(timeout, [reader] {
    dds::SubscriptionMatchedStatus s;
    reader->get_subscription_matched_status(s);
    return s.current_count > 0;
  });
}

}  // namespace acs::bus
