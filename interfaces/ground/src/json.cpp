#include "acs/ground/json.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "acs/dictionary.hpp"
#include "acs/imu_attitude.hpp"
#include "acs/rcs.hpp"
#include "acs/so3.hpp"
#include "acs/units.hpp"

namespace acs::ground {

using nlohmann::json;

namespace {

json vec(const Vec3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json quat(const Quat& q) { return {{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}}; }

}  // namespace

namespace {

// One field's JSON: integers and doubles as numbers, enums as their number, vectors and
// quaternions as objects, arrays as arrays.
template <class T>
json valueJson(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<unsigned>(value);
  } else if constexpr (std::is_same_v<T, Vec3>) {
    return vec(value);
  } else if constexpr (std::is_same_v<T, Quat>) {
    return quat(value);
  } else {
    return value;
  }
}

// Each message with the IDL's field names: one member per row of acs/message_table.hpp. The
// ground's messages: both vehicles' pairs and the operations.
#define ACS_JSON_MESSAGES(M) ACS_MESSAGES_IDEAL(M) ACS_MESSAGES_CSM(M) ACS_MESSAGES_GROUND(M)
template <class Message>
json formOf(const Message& m);
#define ACS_JSON_FIELD(field, ...) {#field, valueJson(m.field)},
#define ACS_JSON_MESSAGE(fsw, idl, rows, about)         \
  template <>                                           \
  json formOf(const fsw& m) {                           \
    return {rows(ACS_JSON_FIELD, ACS_DICTIONARY_SKIP)}; \
  }
ACS_JSON_MESSAGES(ACS_JSON_MESSAGE)
#undef ACS_JSON_MESSAGE
#undef ACS_JSON_FIELD

}  // namespace

json toJson(const StateIn& s) { return formOf(s); }
json toJson(const TorqueOut& t) { return formOf(t); }
json toJson(const ImuSample& s) { return formOf(s); }
json toJson(const JetCommand& j) { return formOf(j); }
json toJson(const TargetIn& t) { return formOf(t); }
json toJson(const Telemetry& t) { return formOf(t); }
json toJson(const CommandIn& c) { return formOf(c); }
json toJson(const CommandResponse& r) { return formOf(r); }
json toJson(const EventRecord& e) { return formOf(e); }

// ---- Topics and their schemas --------------------------------------------------------------

namespace {

enum class Kind { Boolean, Integer, SignedInteger, Number, Quaternion, Vector3, Numbers };

struct Field {
  const char* name;
  Kind kind;
  std::size_t length;  //!< Numbers: how many
  std::string description;
};

template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

template <class T>
Field fieldOf(const char* name, const char* unit, const char* meaning) {
  std::string description = *unit == '\0' ? meaning : std::string("[") + unit + "] " + meaning;
  if constexpr (IsArray<T>::value) {
    static_assert(std::is_arithmetic_v<typename T::value_type>, "an array of numbers");
    return {name, Kind::Numbers, std::tuple_size_v<T>, description};
  } else if constexpr (std::is_same_v<T, Vec3>) {
    return {name, Kind::Vector3, 0, description};
  } else if constexpr (std::is_same_v<T, Quat>) {
    return {name, Kind::Quaternion, 0, description};
  } else if constexpr (std::is_floating_point_v<T>) {
    return {name, Kind::Number, 0, description};
  } else if constexpr (std::is_same_v<T, bool>) {
    return {name, Kind::Boolean, 0, description};
  } else if constexpr (std::is_signed_v<T>) {
    return {name, Kind::SignedInteger, 0, description};
  } else {
    return {name, Kind::Integer, 0, description};
  }
}

// Each ground topic's fields, from the rows of its message (acs/message_table.hpp), keyed by
// the IDL type.
const std::vector<Field>& fieldsOf(TopicId id) {
#define ACS_SCHEMA_FIELD(field, type, init, unit, enumeration, meaning) \
  fieldOf<type>(#field, unit, meaning),
#define ACS_SCHEMA_MESSAGE(fsw, idl, rows, about) \
  {"acs::" #idl, {rows(ACS_SCHEMA_FIELD, ACS_DICTIONARY_SKIP)}},
  static const std::map<std::string, std::vector<Field>> kFields{
      ACS_JSON_MESSAGES(ACS_SCHEMA_MESSAGE)};
#undef ACS_SCHEMA_MESSAGE
#undef ACS_SCHEMA_FIELD
  static const std::vector<Field> none;
  const auto it = kFields.find(topic(id).type);
  return it != kFields.end() ? it->second : none;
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
    case Kind::Boolean:
      s = {{"type", "boolean"}};
      break;
    case Kind::Integer:
      s = {{"type", "integer"}, {"minimum", 0}};
      break;
    case Kind::SignedInteger:
      s = {{"type", "integer"}};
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
    case Kind::Numbers:
      s = {{"type", "array"},
           {"items", numberSchema()},
           {"minItems", f.length},
           {"maxItems", f.length}};
      break;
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

std::optional<std::int32_t> signedAt(const json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_number_integer() &&
      j[key].get<std::int64_t>() >= std::numeric_limits<std::int32_t>::min() &&
      j[key].get<std::int64_t>() <= std::numeric_limits<std::int32_t>::max()) {
    return static_cast<std::int32_t>(j[key].get<std::int64_t>());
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

// The dictionary's name of a mode or severity, or what the page shows for a value it lacks.
const char* modeName(std::uint8_t mode) {
  const char* name = dictionary::nameOf("modes", mode);
  return name != nullptr ? name : "UNKNOWN";
}

std::string severityName(std::uint8_t s) {
  const char* name = dictionary::nameOf("severities", s);
  return name != nullptr ? name : "SEVERITY_" + std::to_string(s);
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

// The IMU as the FDAI shows it: the gimbal angles in degrees and the body's attitude relative
// to the platform, q_PB, while the platform is aligned.
json imuPage(const json& m) {
  json page = json::object();
  const auto outer = signedAt(m, "oga_cnt");
  const auto inner = signedAt(m, "iga_cnt");
  const auto middle = signedAt(m, "mga_cnt");
  if (!outer || !inner || !middle || !m.contains("valid") || !m["valid"].is_boolean()) {
    return page;
  }
  ImuSample sample;
  sample.oga_cnt = *outer;
  sample.iga_cnt = *inner;
  sample.mga_cnt = *middle;
  sample.valid = m["valid"].get<bool>();
  page["imu_valid"] = sample.valid;
  if (checkImuSample(sample) != ImuStatus::Ok) {
    return page;
  }
  const Gimbal231 g = gimbalAngles(sample);
  page["gimbal_deg"] = {{"outer", g.outer * kDegPerRad},
                        {"inner", g.inner * kDegPerRad},
                        {"middle", g.middle * kDegPerRad}};
  page["q_PB"] = quat(fromGimbal231(g));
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
  if (const auto e = vecAt(m, "attitude_error")) {
    page["attitude_error_deg"] = vec(*e * kDegPerRad);
  }
  if (const auto w = vecAt(m, "omega_est_B")) {
    page["omega_est_deg_s"] = vec(*w * kDegPerRad);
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

json Annotator::jetsPage(const json& m) {
  json page = json::object();
  const auto run = unsignedAt<std::uint32_t>(m, "run");
  if (!run || !m.contains("on_ticks") || !m["on_ticks"].is_array() ||
      m["on_ticks"].size() != static_cast<std::size_t>(rcs::kJets)) {
    return page;
  }
  if (*run != propellant_run_) {
    propellant_run_ = *run;
    propellant_used_kg_ = 0.0;
  }
  json lit = json::array();
  double ticks = 0.0;
  for (int j = 0; j < rcs::kJets; ++j) {
    const json& t = m["on_ticks"][static_cast<std::size_t>(j)];
    const double on = t.is_number() ? t.get<double>() : 0.0;
    if (on > 0.0) {
      lit.push_back(std::string(1, std::string_view(rcs::kQuadNames)
                                       .at(static_cast<std::size_t>(j / rcs::kJetsPerQuad))) +
                    std::to_string(j % rcs::kJetsPerQuad + 1));
    }
    ticks += on;
  }
  // Commanded propellant: the on-times at each jet's mass flow (failed jets not known here).
  const double period_kg = ticks * rcs::kTick_s * rcs::kMassFlow_kg_s;
  propellant_used_kg_ += period_kg;
  page["lit"] = lit;
  page["propellant_kg"] = period_kg;
  page["propellant_used_kg"] = propellant_used_kg_;
  return page;
}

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
    case TopicId::Imu:
      m["page"] = imuPage(m);
      break;
    case TopicId::Jets:
      m["page"] = jetsPage(m);
      break;
    case TopicId::Torque:
    case TopicId::RunConfig:
    case TopicId::RunStatus:
    case TopicId::RunEnd:
      break;
  }
}

}  // namespace acs::ground
