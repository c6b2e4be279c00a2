// Who else is on the domain: every remote participant, by name, and the topics it writes,
// kept from Fast DDS's discovery callbacks. It is how a plant notices a second FSW and an FSW
// names the plant it refuses (ICD.md, "One FSW, one plant").
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace acs::bus {

//! A participant on the bus: the prefix of the GUIDs of all its endpoints.
using PeerId = eprosima::fastrtps::rtps::GuidPrefix_t;

class Roster : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  //! Our own participant, left out of every answer.
  void setSelf(const PeerId& self);

  //! The remote participants with a writer on the topic.
  std::vector<PeerId> writersOf(const std::string& topic) const;
  bool writes(const PeerId& peer, const std::string& topic) const;
  //! "'acs-fsw (pid 42 on host)'", or its GUID prefix while its name is not known.
  std::string describe(const PeerId& peer) const;
  //! The peers described, joined by " and ".
  std::string describe(const std::vector<PeerId>& peers) const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

 private:
  std::vector<PeerId> writersOfLocked(const std::string& topic) const;

  mutable std::mutex mutex_;
  PeerId self_{};
  std::map<PeerId, std::string> names_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::string> writers_;  //!< writer → its topic
};

}  // namespace acs::bus
