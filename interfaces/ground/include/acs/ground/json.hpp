// JSON forms of the bus messages, for the console page and the MCAP recordings
// (interfaces/ICD.md, "Ground console: JSON"): each message with the IDL's field names, each
// topic's JSON Schema, and the fields the page shows, derived here (Euler angles, names,
// reasons) so that the page does no rotation or unit arithmetic of its own.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "acs/bus/topics.hpp"
#include "acs/ground/command.hpp"
#include "acs/messages.hpp"

namespace acs::ground {

// The bus's topic table (DDS-free), by the names the ground's code uses.
using bus::kGroundTopics;
using bus::kTopicCount;
using bus::Topic;
using bus::topicByName;
using bus::TopicId;
using bus::topicName;

nlohmann::json toJson(const StateIn& s);
nlohmann::json toJson(const TorqueOut& t);
nlohmann::json toJson(const ImuSample& s);
nlohmann::json toJson(const JetCommand& j);
nlohmann::json toJson(const TargetIn& t);
nlohmann::json toJson(const Telemetry& t);
nlohmann::json toJson(const CommandIn& c);
nlohmann::json toJson(const CommandResponse& r);
nlohmann::json toJson(const EventRecord& e);

//! The JSON Schema of the topic's messages (the MCAP schema, encoding "jsonschema").
std::string jsonSchema(TopicId id);

//! Adds the object "page" to messages for the console: Euler angles of q_NB and q_ND in
//! degrees, the error angle in degrees, the IMU's gimbal angles and q_PB, the jets lit and
//! the propellant they used, mode, status and severity names, a response's
//! reason and the command it answers. It reads the JSON, so recorded and live messages
//! get the same fields; a message lacking what a field needs simply lacks that field.
class Annotator {
 public:
  explicit Annotator(const Dictionary& dictionary) : dictionary_(dictionary) {}

  void annotate(TopicId topic, nlohmann::json& message);
  //! Remembers a command sent (also seen on acs/command), to describe its response.
  void noteCommand(const CommandIn& command);
  const CommandIn* command(std::uint32_t seq) const;

 private:
  nlohmann::json responsePage(const nlohmann::json& message) const;
  nlohmann::json jetsPage(const nlohmann::json& message);

  static constexpr std::size_t kRemembered = 256;
  const Dictionary& dictionary_;
  std::map<std::uint32_t, CommandIn> commands_;
  std::deque<std::uint32_t> order_;
  std::uint32_t propellant_run_ = 0;  //!< the run whose jets' propellant is summed
  double propellant_used_kg_ = 0.0;
};

//! The command or response a JSON message describes, if its fields are all there.
std::optional<CommandIn> commandFromJson(const nlohmann::json& j);
std::optional<CommandResponse> responseFromJson(const nlohmann::json& j);

}  // namespace acs::ground
