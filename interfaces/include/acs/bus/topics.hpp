// The bus's topics, declared once (ICD.md, "Topics" and "QoS"): each topic's name, IDL type,
// QoS and what the ground does with it, one row each. Free of Fast DDS, so that the ground's
// JSON, MCAP and replay build without it; the participant makes its topics from these rows.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace acs::bus {

// clang-format off
//   T(TopicId enumerator, name, IDL type in module acs, reliable, transient_local, depth,
//     ground: recorded, ground: streamed to the page)
#define ACS_TOPICS(T)                                                                           \
  T(State, "acs/state", AttitudeState, true, false, 16, true, true)                             \
  /* transient-local: a torque written before the FSW's writer has discovered the plant's   */  \
  /* reader (discovery is asymmetric, and slow on a lossy link) is still delivered          */  \
  T(Torque, "acs/torque", TorqueCommand, true, true, 16, true, false)                           \
  /* a late or restarted FSW gets the target in force */                                        \
  T(Target, "acs/target", AttitudeTarget, true, true, 1, true, true)                            \
  T(Telemetry, "acs/telemetry", AcsTelemetry, false, false, 16, true, true)                     \
  /* volatile: a restarted FSW must never get an old command again */                           \
  T(Command, "acs/command", Command, true, false, 32, true, false)                              \
  T(CommandResponse, "acs/command_response", AcsCommandResponse, true, false, 32, true, true)   \
  /* a late ground gets the recent events */                                                    \
  T(Event, "acs/event", Event, true, true, 64, true, true)                                      \
  /* the csm vehicle's sample and command: as acs/state and acs/torque */                       \
  T(Imu, "acs/imu", ImuCounts, true, false, 16, true, true)                                     \
  T(Jets, "acs/jets", JetOnTimes, true, true, 16, true, true)                                   \
  /* a late or restarted FSW gets the run configuration in force */                             \
  T(RunConfig, "acs/run_config", RunConfig, true, true, 1, false, false)                        \
  /* a plant matched again after a pause gets the word on its run */                            \
  T(RunStatus, "acs/run_status", RunStatus, true, true, 16, false, false)                       \
  /* volatile: a restarted FSW never gets the end of a plant it did not serve */                \
  T(RunEnd, "acs/run_end", RunEnd, true, false, 1, false, false)
// clang-format on

#define ACS_TOPIC_ID(id, ...) id,
enum class TopicId { ACS_TOPICS(ACS_TOPIC_ID) };
#undef ACS_TOPIC_ID

struct TopicQos {
  bool reliable;
  bool transient_local;
  std::int32_t depth;  //!< keep-last depth
};

struct Topic {
  TopicId id;
  const char* name;
  const char* type;  //!< the IDL type, also the MCAP schema's name
  TopicQos qos;
  bool recorded;  //!< written to the ground's recordings and replayed
  bool streamed;  //!< sent to the console page
};

#define ACS_TOPIC_ROW(id, name, type, reliable, transient_local, depth, recorded, streamed) \
  Topic{TopicId::id, name, "acs::" #type, {reliable, transient_local, depth}, recorded, streamed},
//! Every topic of the bus, in TopicId order.
inline constexpr std::array kTopics{ACS_TOPICS(ACS_TOPIC_ROW)};
#undef ACS_TOPIC_ROW
constexpr int kTopicCount = static_cast<int>(kTopics.size());

constexpr const Topic& topic(TopicId id) { return kTopics[static_cast<std::size_t>(id)]; }
constexpr const char* topicName(TopicId id) { return topic(id).name; }

namespace detail {
constexpr std::size_t recordedCount() {
  std::size_t n = 0;
  for (const Topic& t : kTopics) {
    n += t.recorded ? 1 : 0;
  }
  return n;
}
}  // namespace detail

//! The topics the ground records (and replays), in TopicId order.
inline constexpr std::array<Topic, detail::recordedCount()> kGroundTopics = [] {
  std::array<Topic, detail::recordedCount()> out{};
  std::size_t n = 0;
  for (const Topic& t : kTopics) {
    if (t.recorded) {
      out[n++] = t;
    }
  }
  return out;
}();

//! The topic of that name, of every topic of the bus.
constexpr std::optional<TopicId> topicByName(std::string_view name) {
  for (const Topic& t : kTopics) {
    if (name == t.name) {
      return t.id;
    }
  }
  return std::nullopt;
}

}  // namespace acs::bus
