#include "acs/bus/roster.hpp"

#include <algorithm>
#include <sstream>

namespace acs::bus {

namespace rtps = eprosima::fastrtps::rtps;

void Roster::setSelf(const PeerId& self) {
  const std::lock_guard<std::mutex> lock(mutex_);
  self_ = self;
}

std::vector<PeerId> Roster::writersOf(const std::string& topic) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return writersOfLocked(topic);
}

std::vector<PeerId> Roster::writersOfLocked(const std::string& topic) const {
  std::vector<PeerId> peers;
  for (const auto& [guid, writer_topic] : writers_) {
    const PeerId& peer = guid.guidPrefix;
    if (writer_topic == topic && peer != self_ &&
        (peers.empty() || peers.back() != peer)) {  // a map keeps one peer's writers together
      peers.push_back(peer);
    }
  }
  return peers;
}

bool Roster::writes(const PeerId& peer, const std::string& topic) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return std::any_of(writers_.begin(), writers_.end(), [&](const auto& writer) {
    return writer.first.guidPrefix == peer && writer.second == topic;
  });
}

std::string Roster::describe(const PeerId& peer) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = names_.find(peer);
  if (it != names_.end()) {
    return "'" + it->second + "'";
  }
  std::ostringstream prefix;
  prefix << "participant " << peer;
  return prefix.str();
}

std::string Roster::describe(const std::vector<PeerId>& peers) const {
  std::string text;
  for (const PeerId& peer : peers) {
    text += (text.empty() ? "" : " and ") + describe(peer);
  }
  return text;
}

void Roster::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* /*participant*/,
                                      rtps::ParticipantDiscoveryInfo&& info) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const PeerId& peer = info.info.m_guid.guidPrefix;
  if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT) {
    names_[peer] = info.info.m_participantName.to_string();
    return;
  }
  // Removed (it left) or dropped (its lease ran out): so are all its writers.
  names_.erase(peer);
  for (auto it = writers_.begin(); it != writers_.end();) {
    it = it->first.guidPrefix == peer ? writers_.erase(it) : std::next(it);
  }
}

void Roster::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* /*participant*/,
                                    rtps::WriterDiscoveryInfo&& info) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
    writers_.erase(info.info.guid());
  } else if (names_.count(info.info.guid().guidPrefix) > 0) {  // not of a participant gone
    writers_[info.info.guid()] = info.info.topicName().to_string();
  }
}

}  // namespace acs::bus
