#include "acs/ground/json.hpp"

#include <cmath>
#include <limits>

#include "acs/so3.hpp"
#include "acs/units.hpp"

namespace acs::ground {

using nlohmann::json;

namespace {

json vec(const Vec3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json quat(const Quat& q) { return {{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}}; }

}  // namespace

json toJson(const StateIn& s) {
  return {{"run", s.run},
          {"step", s.step},
          {"t_s", s.t_s},
          {"q_NB", quat(s.q_NB)},
          {"omega_BN_B", vec(s.omega_BN_B)}};
}

json toJson(const TorqueOut& t) {
  return {{"run", t.run}, {"step", t.step}, {"torque_B", vec(t.torque_B)}};
}

json toJson(const TargetIn& t) {
  return {{"seq", t.seq},
          {"q_ND", quat(t.q_ND)},
          {"omega_DN_D", vec(t.omega_DN_D)},
          {"omega_dot_DN_D", vec(t.omega_dot_DN_D)}};
}

json toJson(const Telemetry& t) {
  return {{"run", t.run},
          {"step", t.step},
          {"mode", static_cast<unsigned>(t.mode)},
          {"faults", t.faults},
          {"attitude_error", vec(t.attitude_error)},
          {"rate_error", vec(t.rate_error)},
          {"error_angle", t.error_angle},
          {"torque_B", vec(t.torque_B)},
          {"rejected_states", t.rejected_states},
          {"rejected_targets", t.rejected_targets},
          {"stale_steps", t.stale_steps},
          {"omega_est_B", vec(t.omega_est_B)},
          {"jets_on", t.jets_on},
          {"jet_firings", t.jet_firings},
          {"commands_accepted", t.commands_accepted},
          {"commands_rejected", t.commands_rejected},
          {"law_valid", t.law_valid}};
}

json toJson(const CommandIn& c) { return {{"seq", c.seq}, {"opcode", c.opcode}, {"args", c.args}}; }

json toJson(const CommandResponse& r) {
  return {{"run", r.run},
          {"step", r.step},
          {"seq", r.seq},
          {"opcode", r.opcode},
          {"status", static_cast<unsigned>(r.status)},
          {"argument", r.argument}};
}

json toJson(const EventRecord& e) {
  return {{"run", e.run},
          {"step", e.step},
          {"id", e.id},
          {"severity", static_cast<unsigned>(e.severity)},
          {"values", e.values}};
}

// ---- Topics and their schemas --------------------------------------------------------------

namespace {

enum class Kind { Integer, Number, Quaternion, Vector3, Numbers4, Numbers6 };

struct Field {
  const char* name;
  Kind kind;
  const char* description;
};

// Each type's fields as the IDL declares them (interfaces/acs.idl), with unit and frame.
const std::vector<Field>& fieldsOf(TopicId id) {
  static const std::vector<Field> state{{"run", Kind::Integer, "run number"},
                                        {"step", Kind::Integer, "control step k"},
                                        {"t_s", Kind::Number, "[s] k h"},
                                        {"q_NB", Kind::Quaternion, "body to inertial"},
                                        {"omega_BN_B", Kind::Vector3, "[rad/s] in B"}};
  static const std::vector<Field> torque{{"run", Kind::Integer, "run number"},
                                         {"step", Kind::Integer, "answered step"},
                                         {"torque_B", Kind::Vector3, "[N m] in B"}};
  static const std::vector<Field> target{{"seq", Kind::Integer, "target number"},
                                         {"q_ND", Kind::Quaternion, "target to inertial"},
                                         {"omega_DN_D", Kind::Vector3, "[rad/s] in D"},
                                         {"omega_dot_DN_D", Kind::Vector3, "[rad/s^2] in D"}};
  static const std::vector<Field> telemetry{
      {"run", Kind::Integer, "run number"},
      {"step", Kind::Integer, "FSW step"},
      {"mode", Kind::Integer, "0 STANDBY, 1 TRACK, 2 SAFE"},
      {"faults", Kind::Integer, "fault bits of this step"},
      {"attitude_error", Kind::Vector3, "[rad] e_q in B"},
      {"rate_error", Kind::Vector3, "[rad/s] e_omega in B"},
      {"error_angle", Kind::Number, "[rad] geodesic error to the reference"},
      {"torque_B", Kind::Vector3, "[N m] commanded, in B"},
      {"rejected_states", Kind::Integer, "count"},
      {"rejected_targets", Kind::Integer, "count"},
      {"stale_steps", Kind::Integer, "count"},
      {"omega_est_B", Kind::Vector3, "[rad/s] rate the law used"},
      {"jets_on", Kind::Integer, "jets firing this period"},
      {"jet_firings", Kind::Integer, "jet starts since reset"},
      {"commands_accepted", Kind::Integer, "count"},
      {"commands_rejected", Kind::Integer, "count"},
      {"law_valid", Kind::Integer, "1: the law ran on this step's input; 0: its fields are zero"}};
  static const std::vector<Field> command{{"seq", Kind::Integer, "sequence number"},
                                          {"opcode", Kind::Integer, "opcode"},
                                          {"args", Kind::Numbers6, "arguments, SI units"}};
  static const std::vector<Field> response{
      {"run", Kind::Integer, "run number"},
      {"step", Kind::Integer, "step that applied or refused it"},
      {"seq", Kind::Integer, "the command's sequence number"},
      {"opcode", Kind::Integer, "the command's opcode"},
      {"status", Kind::Integer, "0 OK, 1 UNKNOWN_OPCODE, 2 BAD_ARGUMENT, 3 REFUSED, 4 DUPLICATE"},
      {"argument", Kind::Integer, "index of the bad argument, 255 none"}};
  static const std::vector<Field> event{{"run", Kind::Integer, "run number"},
                                        {"step", Kind::Integer, "step"},
                                        {"id", Kind::Integer, "event id"},
                                        {"severity", Kind::Integer, "0 DIAGNOSTIC ... 5 FATAL"},
                                        {"values", Kind::Numbers4, "four numbers about it"}};
  switch (id) {
    case TopicId::State:
      return state;
    case TopicId::Torque:
      return torque;
    case TopicId::Target:
      return target;
    case TopicId::Telemetry:
      return telemetry;
    case TopicId::Command:
      return command;
    case TopicId::CommandResponse:
      return response;
    case TopicId::Event:
      return event;
    case TopicId::Imu:  // the csm vehicle's lockstep pair is not a ground topic (kGroundTopics)
    case TopicId::Jets:
    case TopicId::RunConfig:  // nor the plant's run handshake
    case TopicId::RunStatus:
    case TopicId::RunEnd:
      break;
  }
  static const std::vector<Field> none;
  return none;
}

// A double crosses JSON as a number, or null when it is not finite (JSON has no NaN).
json numberSchema() { return {{"type", json::array({"number", "null"})}}; }

json objectSchema(std::initializer_list<const char*> names) {
  json properties = json::object();
  json required = json::array();
  for (const char* n : names) {
    properties[n] = numberSchema();
    required.push_back(n);
  }
  return {{"type", "object"}, {"properties", properties}, {"required", required}};
}

json fieldSchema(const Field& f) {
  json s;
  switch (f.kind) {
    case Kind::Integer:
      s = {{"type", "integer"}, {"minimum", 0}};
      break;
    case Kind::Number:
      s = numberSchema();
      break;
    case Kind::Quaternion:
      s = objectSchema({"w", "x", "y", "z"});
      break;
    case Kind::Vector3:
      s = objectSchema({"x", "y", "z"});
      break;
    case Kind::Numbers4:
    case Kind::Numbers6: {
      const int n = f.kind == Kind::Numbers4 ? kEventValues : kCommandArgs;
      s = {{"type", "array"}, {"items", numberSchema()}, {"minItems", n}, {"maxItems", n}};
      break;
    }
  }
  s["description"] = f.description;
  return s;
}

}  // namespace

std::string jsonSchema(TopicId id) {
  json properties = json::object();
  json required = json::array();
  for (const Field& f : fieldsOf(id)) {
    properties[f.name] = fieldSchema(f);
    required.push_back(f.name);
  }
  return json{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
              {"title", topic(id).type},
              {"type", "object"},
              {"properties", properties},
              {"required", required}}
      .dump();
}

// ---- Reading messages back -----------------------------------------------------------------

namespace {

std::optional<double> numberAt(const json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_number()) {
    return j[key].get<double>();
  }
  return std::nullopt;
}

template <class T>
std::optional<T> unsignedAt(const json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_number_unsigned() &&
      j[key].get<std::uint64_t>() <= std::numeric_limits<T>::max()) {
    return static_cast<T>(j[key].get<std::uint64_t>());
  }
  return std::nullopt;
}

std::optional<Quat> quatAt(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) {
    return std::nullopt;
  }
  const json& q = j[key];
  const auto w = numberAt(q, "w");
  const auto x = numberAt(q, "x");
  const auto y = numberAt(q, "y");
  const auto z = numberAt(q, "z");
  if (!w || !x || !y || !z) {
    return std::nullopt;
  }
  const Quat r(*w, *x, *y, *z);
  // Only a quaternion near unit length is an attitude worth drawing.
  return std::isfinite(r.norm()) && std::fabs(r.norm() - 1.0) < 1e-3
             ? std::optional<Quat>(r.normalized())
             : std::nullopt;
}

std::optional<Vec3> vecAt(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) {
    return std::nullopt;
  }
  const auto x = numberAt(j[key], "x");
  const auto y = numberAt(j[key], "y");
  const auto z = numberAt(j[key], "z");
  return x && y && z ? std::optional<Vec3>(Vec3(*x, *y, *z)) : std::nullopt;
}

json eulerDeg(const Quat& q) {
  const Euler321 e = toEuler321(q);
  return {
      {"roll", e.roll * kDegPerRad}, {"pitch", e.pitch * kDegPerRad}, {"yaw", e.yaw * kDegPerRad}};
}

const char* modeName(std::uint64_t mode) {
  switch (mode) {
    case static_cast<std::uint64_t>(Mode::Standby):
      return "STANDBY";
    case static_cast<std::uint64_t>(Mode::Track):
      return "TRACK";
    case static_cast<std::uint64_t>(Mode::Safe):
      return "SAFE";
    default:
      return "UNKNOWN";
  }
}

std::string severityName(std::uint8_t s) {
  static const char* const names[] = {"DIAGNOSTIC", "ACTIVITY_LO", "ACTIVITY_HI",
                                      "WARNING_LO", "WARNING_HI",  "FATAL"};
  return s < 6 ? names[s] : "SEVERITY_" + std::to_string(s);
}

}  // namespace

std::optional<CommandIn> commandFromJson(const json& j) {
  const auto seq = unsignedAt<std::uint32_t>(j, "seq");
  const auto opcode = unsignedAt<std::uint16_t>(j, "opcode");
  if (!seq || !opcode || !j.contains("args") || !j["args"].is_array() ||
      j["args"].size() != static_cast<std::size_t>(kCommandArgs)) {
    return std::nullopt;
  }
  CommandIn c;
  c.seq = *seq;
  c.opcode = *opcode;
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    const json& a = j["args"][i];
    c.args[i] = a.is_number() ? a.get<double>() : std::nan("");
  }
  return c;
}

std::optional<CommandResponse> responseFromJson(const json& j) {
  const auto run = unsignedAt<std::uint32_t>(j, "run");
  const auto step = unsignedAt<std::uint64_t>(j, "step");
  const auto seq = unsignedAt<std::uint32_t>(j, "seq");
  const auto opcode = unsignedAt<std::uint16_t>(j, "opcode");
  const auto status = unsignedAt<std::uint8_t>(j, "status");
  const auto argument = unsignedAt<std::uint8_t>(j, "argument");
  if (!run || !step || !seq || !opcode || !status || !argument) {
    return std::nullopt;
  }
  return CommandResponse{*run,     *step, *seq, *opcode, static_cast<CommandStatus>(*status),
                         *argument};
}

void Annotator::noteCommand(const CommandIn& command) {
  if (commands_.insert_or_assign(command.seq, command).second) {
    order_.push_back(command.seq);
  }
  if (order_.size() > kRemembered) {
    commands_.erase(order_.front());
    order_.pop_front();
  }
}

const CommandIn* Annotator::command(std::uint32_t seq) const {
  const auto it = commands_.find(seq);
  return it == commands_.end() ? nullptr : &it->second;
}

namespace {

json statePage(const json& m) {
  json page = json::object();
  if (const auto q = quatAt(m, "q_NB")) {
    page["euler321_deg"] = eulerDeg(*q);
  }
  if (const auto w = vecAt(m, "omega_BN_B")) {
    page["omega_deg_s"] = vec(*w * kDegPerRad);
  }
  return page;
}

json targetPage(const json& m) {
  const auto q = quatAt(m, "q_ND");
  return q ? json{{"euler321_deg", eulerDeg(*q)}} : json::object();
}

json telemetryPage(const json& m) {
  json page = json::object();
  if (const auto a = numberAt(m, "error_angle")) {
    page["error_angle_deg"] = *a * kDegPerRad;
  }
  if (const auto mode = unsignedAt<std::uint8_t>(m, "mode")) {
    page["mode_name"] = modeName(*mode);
  }
  return page;
}

json eventPage(const json& m, const Dictionary& d) {
  json page = json::object();
  if (const auto s = unsignedAt<std::uint8_t>(m, "severity")) {
    page["severity_name"] = severityName(*s);
  }
  if (const auto id = unsignedAt<std::uint16_t>(m, "id")) {
    const EventSpec* e = d.event(*id);
    page["name"] = e != nullptr ? json(e->name) : json();
  }
  return page;
}

}  // namespace

json Annotator::responsePage(const json& m) const {
  const auto r = responseFromJson(m);
  if (!r) {
    return json::object();
  }
  const CommandIn* sent = command(r->seq);
  json page = responseJson(*r, sent, dictionary_);
  if (sent == nullptr) {
    return page;
  }
  page["command"] = commandJson(*sent, dictionary_);
  // The attitude a slew commands, by the opcode's contract (3-2-1 angles in args 0-2).
  if (r->status == CommandStatus::Ok &&
      sent->opcode == static_cast<std::uint16_t>(Opcode::SlewTo)) {
    page["target_euler321_deg"] = {{"roll", sent->args[0] * kDegPerRad},
                                   {"pitch", sent->args[1] * kDegPerRad},
                                   {"yaw", sent->args[2] * kDegPerRad}};
  }
  return page;
}

void Annotator::annotate(TopicId topic, json& m) {
  if (!m.is_object()) {
    return;
  }
  switch (topic) {
    case TopicId::State:
      m["page"] = statePage(m);
      break;
    case TopicId::Target:
      m["page"] = targetPage(m);
      break;
    case TopicId::Telemetry:
      m["page"] = telemetryPage(m);
      break;
    case TopicId::CommandResponse:
      m["page"] = responsePage(m);
      break;
    case TopicId::Event:
      m["page"] = eventPage(m, dictionary_);
      break;
    case TopicId::Command:
      if (const auto c = commandFromJson(m)) {
        noteCommand(*c);
      }
      break;
    case TopicId::Torque:
    case TopicId::Imu:  // not ground topics (kGroundTopics)
    case TopicId::Jets:
    case TopicId::RunConfig:
    case TopicId::RunStatus:
    case TopicId::RunEnd:
      break;
  }
}

}  // namespace acs::ground
