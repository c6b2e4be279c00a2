#include "acs/ground/bus.hpp"

#include <chrono>
#include <optional>
#include <type_traits>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDescription.hpp>

#include "acs/bus/wire.hpp"

namespace acs::ground {

namespace dds = eprosima::fastdds::dds;
namespace wire = bus::wire;
using bus::fromWire;
using bus::toWire;

namespace {
std::uint64_t nowNs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}
}  // namespace

GroundBus::GroundBus(const bus::BusOptions& options, Feed& feed,
                     std::function<void(const CommandResponse&)> on_response)
    : feed_(feed),
      on_response_(std::move(on_response)),
      listener_(*this),
      participant_(std::make_unique<bus::Participant>(options)) {
  if (!participant_->ok()) {
    error_ = participant_->error();
    return;
  }
  command_ = participant_->writer(TopicId::Command);
  for (const Topic& t : kGroundTopics) {
    // No reader of acs/command: it would match our own writer and hide whether an FSW reads
    // (Fast DDS 2.9 cannot list the matched readers); the commands we send are recorded as
    // we send them.
    if (t.id == TopicId::Command) {
      continue;
    }
    // Our listener from the reader's creation on: a transient-local history (the target in
    // force) can arrive before create_datareader returns, and a listener set after it missed it.
    dds::DataReader*& r = readers_[static_cast<std::size_t>(t.id)];
    r = participant_->reader(t.id, &listener_);
    if (r == nullptr || command_ == nullptr) {
      error_ = participant_->error();
      return;
    }
  }
}

GroundBus::~GroundBus() {
  // No callback may reach a half-destroyed bridge: detach before the participant goes.
  for (dds::DataReader* r : readers_) {
    if (r != nullptr) {
      r->set_listener(nullptr);
    }
  }
}

bool GroundBus::send(const CommandIn& command) {
  dds::PublicationMatchedStatus matched;
  command_->get_publication_matched_status(matched);
  wire::Command w = toWire(command);
  if (matched.current_count == 0 || !command_->write(&w)) {
    return false;
  }
  const std::uint64_t now = nowNs();
  feed_.accept(TopicId::Command, toJson(command), now, now);
  return true;
}

void GroundBus::Listener::on_data_available(dds::DataReader* reader) { bus_.drain(reader); }

template <class Wire>
void GroundBus::drainAs(dds::DataReader* reader, TopicId topic) {
  Wire w;
  dds::SampleInfo info;
  while (reader->take_next_sample(&w, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) {
      continue;
    }
    const auto plain = fromWire(w);
    const std::int64_t source_ns = info.source_timestamp.to_ns();
    feed_.accept(topic, toJson(plain), nowNs(),
                 source_ns > 0 ? static_cast<std::uint64_t>(source_ns) : 0);
    if constexpr (std::is_same_v<Wire, wire::AcsCommandResponse>) {
      on_response_(plain);
    }
  }
}

void GroundBus::drain(dds::DataReader* reader) {
  // By the reader's topic, not by readers_: it may be called before create_datareader returns.
  const std::optional<TopicId> id = topicByName(reader->get_topicdescription()->get_name());
  const auto is = [&](TopicId t) { return id == t; };
  if (is(TopicId::State)) {
    drainAs<wire::AttitudeState>(reader, TopicId::State);
  } else if (is(TopicId::Torque)) {
    drainAs<wire::TorqueCommand>(reader, TopicId::Torque);
  } else if (is(TopicId::Imu)) {
    drainAs<wire::ImuCounts>(reader, TopicId::Imu);
  } else if (is(TopicId::Jets)) {
    drainAs<wire::JetOnTimes>(reader, TopicId::Jets);
  } else if (is(TopicId::Target)) {
    drainAs<wire::AttitudeTarget>(reader, TopicId::Target);
  } else if (is(TopicId::Telemetry)) {
    drainAs<wire::AcsTelemetry>(reader, TopicId::Telemetry);
  } else if (is(TopicId::CommandResponse)) {
    drainAs<wire::AcsCommandResponse>(reader, TopicId::CommandResponse);
  } else if (is(TopicId::Event)) {
    drainAs<wire::Event>(reader, TopicId::Event);
  }
}

}  // namespace acs::ground
