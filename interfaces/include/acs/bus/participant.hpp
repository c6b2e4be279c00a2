// One DDS participant with the ACS topics and their QoS (ICD.md), in one place.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "acs/bus/inbox.hpp"
#include "acs/bus/roster.hpp"
#include "acs/bus/run_mode.hpp"
#include "acs/bus/topics.hpp"

namespace acs::bus {

struct BusOptions {
  std::uint32_t domain = 0;
  std::string name = "acs";  //!< the participant is named "<name> (pid P on HOST)"
  //! Empty: loopback only, unicast discovery to 127.0.0.1. Otherwise the UDP interfaces
  //! to use and the discovery peers (addresses), for SIL across hosts.
  std::vector<std::string> interfaces;
  std::vector<std::string> peers;
  //! The bus as it was before its latency work (ICD.md, "Waiting and timing"): takeNext
  //! polls the reader, and every sample restarts Fast DDS's NACK-suppression timer and
  //! carries a heartbeat. Only for tools/sil-bench's before-and-after figures.
  bool baseline = false;
};

using Seconds = std::chrono::duration<double>;

class Participant {
 public:
  //! Creates the participant and its publisher/subscriber; check ok() and error().
  explicit Participant(const BusOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  bool ok() const { return participant_ != nullptr; }
  const std::string& error() const { return error_; }
  std::uint32_t domain() const { return domain_; }
  //! The other participants on the domain and what they write.
  const Roster& roster() const { return roster_; }

  //! A writer or reader with the topic's QoS; nullptr (and error()) on failure. A reader
  //! given a listener has it from its creation on, so that a transient-local history
  //! delivered at once reaches it; otherwise its listener is an Inbox (takeNext).
  eprosima::fastdds::dds::DataWriter* writer(TopicId topic);
  eprosima::fastdds::dds::DataReader* reader(
      TopicId topic, eprosima::fastdds::dds::DataReaderListener* listener = nullptr);

 private:
  eprosima::fastdds::dds::Topic* topic(TopicId id);

  std::uint32_t domain_;
  bool baseline_;
  std::string error_;
  Roster roster_;  //!< the participant's listener; outlives it (deleted in ~Participant)
  std::vector<std::unique_ptr<Inbox>> inboxes_;  //!< the readers' listeners, likewise
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Topic* topics_[kTopicCount] = {};
};

//! Waits until the writer (reader) is matched with at least one remote endpoint.
bool waitForMatch(eprosima::fastdds::dds::DataWriter* writer, Seconds timeout);
bool waitForMatch(eprosima::fastdds::dds::DataReader* reader, Seconds timeout);

//! Takes the next valid sample, waiting up to timeout for one; *from is its writer's
//! participant.
template <class T>
std::optional<T> takeNext(eprosima::fastdds::dds::DataReader* reader, Seconds timeout,
                          PeerId* from = nullptr) {
  // Participant::reader gives each reader an Inbox as its listener (not in the baseline); a
  // reader without one, or whose listener was replaced, is polled.
  if (const auto* inbox = dynamic_cast<const Inbox*>(reader->get_listener())) {
    const auto sample = inbox->next(timeout);
    if (!sample) {
      return std::nullopt;
    }
    if (from != nullptr) {
      *from = sample->from;
    }
    return *static_cast<const T*>(sample->data.get());
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        if (from != nullptr) {
          *from = info.sample_identity.writer_guid().guidPrefix;
        }
        return sample;
      }
    }
    const Seconds left = deadline - std::chrono::steady_clock::now();
    if (left <= Seconds::zero()) {
      return std::nullopt;
    }
    const double s = left.count();
    const auto whole = static_cast<std::int32_t>(s);
    reader->wait_for_unread_message(
        eprosima::fastrtps::Duration_t(whole, static_cast<std::uint32_t>((s - whole) * 1e9)));
  }
}

}  // namespace acs::bus
