#include "acs/ground/command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "acs/dictionary.hpp"
#include "acs/units.hpp"

namespace acs::ground {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxName = 64;
constexpr std::size_t kMaxUnit = 32;
constexpr std::size_t kMaxCommands = 256;
constexpr std::size_t kMaxEvents = 4096;

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

bool isName(const std::string& s, bool upper) {
  return !s.empty() && s.size() <= kMaxName && std::all_of(s.begin(), s.end(), [upper](char c) {
    const bool letter = upper ? (c >= 'A' && c <= 'Z') : (c >= 'a' && c <= 'z');
    return letter || (c >= '0' && c <= '9') || c == '_';
  });
}

// The degree form of an SI angle unit ("rad/s" -> "deg/s"); empty for other units.
std::string degreeForm(const std::string& unit) {
  return unit.rfind("rad", 0) == 0 ? "deg" + unit.substr(3) : std::string();
}

// A JSON value that is a 16-bit unsigned integer.
std::optional<std::uint16_t> asOpcode(const json& v) {
  if (v.is_number_unsigned() && v.get<std::uint64_t>() <= 0xFFFFU) {
    return static_cast<std::uint16_t>(v.get<std::uint64_t>());
  }
  return std::nullopt;
}

std::optional<double> finiteNumber(const json& v) {
  if (v.is_number() && std::isfinite(v.get<double>())) {
    return v.get<double>();
  }
  return std::nullopt;
}

// An optional range bound of an argument (null: none); "" or why it is not one.
std::string parseBound(const json& a, const char* key, std::optional<double>& bound) {
  if (!a.contains(key) || a[key].is_null()) {
    return {};
  }
  bound = finiteNumber(a[key]);
  return bound ? std::string() : "\"" + std::string(key) + "\" must be a finite number";
}

std::string parseFlag(const json& a, const char* key, bool& flag) {
  if (!a.contains(key)) {
    return {};
  }
  if (!a[key].is_boolean()) {
    return "\"" + std::string(key) + "\" must be true or false";
  }
  flag = a[key].get<bool>();
  return {};
}

// One argument of the dictionary; "" or why it is not one.
std::string parseArgument(const json& a, ArgumentSpec& spec) {
  if (!a.is_object() || !a.contains("name") || !a["name"].is_string() ||
      !isName(a["name"].get<std::string>(), false)) {
    return "an argument needs a \"name\" of lower-case letters, digits and _";
  }
  spec.name = a["name"].get<std::string>();
  if (a.contains("unit")) {
    if (!a["unit"].is_string() || a["unit"].get<std::string>().size() > kMaxUnit) {
      return "argument " + spec.name + ": \"unit\" must be a short string";
    }
    spec.unit = a["unit"].get<std::string>();
  }
  const json range = a.contains("range") ? a["range"] : json::object();
  if (!range.is_object()) {
    return "argument " + spec.name + ": \"range\" must be an object";
  }
  for (const std::string& e :
       {parseBound(range, "min", spec.min), parseBound(range, "max", spec.max),
        parseFlag(range, "min_exclusive", spec.min_exclusive),
        parseFlag(range, "max_exclusive", spec.max_exclusive)}) {
    if (!e.empty()) {
      return "argument " + spec.name + ": " + e;
    }
  }
  if (spec.min && spec.max && *spec.min > *spec.max) {
    return "argument " + spec.name + ": min is above max";
  }
  return {};
}

// One command of the dictionary; "" or why it is not one.
std::string parseCommand(const json& c, CommandSpec& spec) {
  if (!c.is_object() || !c.contains("name") || !c["name"].is_string() ||
      !isName(c["name"].get<std::string>(), true)) {
    return "a command needs a \"name\" of upper-case letters, digits and _";
  }
  spec.name = c["name"].get<std::string>();
  const std::optional<std::uint16_t> opcode =
      c.contains("opcode") ? asOpcode(c["opcode"]) : std::nullopt;
  if (!opcode) {
    return spec.name + ": \"opcode\" must be an integer 0-65535";
  }
  spec.opcode = *opcode;
  const json args = c.contains("arguments") ? c["arguments"] : json::array();
  if (!args.is_array() || args.size() > static_cast<std::size_t>(kCommandArgs)) {
    return spec.name + ": \"arguments\" must be a list of at most " + std::to_string(kCommandArgs);
  }
  for (const json& a : args) {
    ArgumentSpec arg;
    if (std::string e = parseArgument(a, arg); !e.empty()) {
      return spec.name + ": " + e;
    }
    for (const ArgumentSpec& other : spec.args) {
      if (other.name == arg.name) {
        return spec.name + ": argument " + arg.name + " given twice";
      }
    }
    spec.args.push_back(arg);
  }
  return {};
}

std::string parseEvents(const json& events, std::vector<EventSpec>& out) {
  if (!events.is_array() || events.size() > kMaxEvents) {
    return "\"events\" must be a list of at most " + std::to_string(kMaxEvents);
  }
  for (const json& e : events) {
    const std::optional<std::uint16_t> id =
        e.is_object() && e.contains("id") ? asOpcode(e["id"]) : std::nullopt;
    if (!id || !e.contains("name") || !e["name"].is_string() ||
        e["name"].get<std::string>().size() > kMaxName) {
      return "an event needs an \"id\" 0-65535 and a short \"name\"";
    }
    out.push_back(EventSpec{*id, e["name"].get<std::string>()});
  }
  return {};
}

// One named argument's value in the dictionary's unit; "" or why not.
std::string argumentValue(const ArgumentSpec& spec, const json& v, double& out) {
  const std::string deg = degreeForm(spec.unit);
  const std::string units = spec.unit.empty() ? "no unit" : spec.unit;
  const std::string allowed = deg.empty() ? "\"" + units + "\"" : spec.unit + " or " + deg;
  if (v.is_object()) {
    if (v.size() != 2 || !v.contains("value") || !v.contains("unit") || !v["unit"].is_string()) {
      return "argument " + spec.name + ": an object must be {\"value\": x, \"unit\": " + allowed +
             "}";
    }
    const std::string unit = v["unit"].get<std::string>();
    if (unit != spec.unit && (deg.empty() || unit != deg)) {
      return "argument " + spec.name + ": unit \"" + unit + "\" is not " + allowed;
    }
    const std::optional<double> x = finiteNumber(v["value"]);
    if (!x) {
      return "argument " + spec.name + ": \"value\" must be a finite number";
    }
    out = unit == spec.unit ? *x : *x * kRadPerDeg;
    return {};
  }
  const std::optional<double> x = finiteNumber(v);
  if (!x) {
    return "argument " + spec.name + " must be a finite number [" + units +
           "] or {\"value\": x, \"unit\": " + allowed + "}";
  }
  out = *x;
  return {};
}

std::string argumentNames(const CommandSpec& spec) {
  std::string names;
  for (const ArgumentSpec& a : spec.args) {
    names += (names.empty() ? "" : ", ") + a.name;
  }
  return names.empty() ? "none" : names;
}

std::string namedArguments(const CommandSpec& spec, const json& args, CommandIn& command) {
  if (!args.is_object()) {
    return "\"args\" of " + spec.name + " must be an object naming " + argumentNames(spec) +
           ", or a list of raw values";
  }
  for (const auto& item : args.items()) {
    bool known = false;
    for (const ArgumentSpec& a : spec.args) {
      known = known || a.name == item.key();
    }
    if (!known) {
      return spec.name + " has no argument \"" + item.key() +
             "\"; its arguments: " + argumentNames(spec);
    }
  }
  for (std::size_t i = 0; i < spec.args.size(); ++i) {
    const ArgumentSpec& a = spec.args[i];
    if (!args.contains(a.name)) {
      return spec.name + " needs argument \"" + a.name + "\"" +
             (a.unit.empty() ? "" : " [" + a.unit + "]");
    }
    if (std::string e = argumentValue(a, args[a.name], command.args[i]); !e.empty()) {
      return e;
    }
  }
  return {};
}

std::string rawArguments(const json& args, CommandIn& command) {
  if (!args.is_array() || args.size() > static_cast<std::size_t>(kCommandArgs)) {
    return "\"args\" as a list takes at most " + std::to_string(kCommandArgs) + " numbers";
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::optional<double> x = finiteNumber(args[i]);
    if (!x) {
      return "\"args\"[" + std::to_string(i) + "] must be a finite number";
    }
    command.args[i] = *x;
  }
  return {};
}

// The opcode of "opcode"; "" or why not. spec is null for an opcode the dictionary lacks.
std::string opcodeOf(const json& v, const Dictionary& d, CommandIn& c, const CommandSpec*& spec) {
  if (v.is_string()) {
    spec = d.byName(v.get<std::string>());
    if (spec == nullptr) {
      return "opcode \"" + v.get<std::string>() +
             "\" is not in the dictionary; known: " + d.commandNames();
    }
    c.opcode = spec->opcode;
    return {};
  }
  const std::optional<std::uint16_t> opcode = asOpcode(v);
  if (!opcode) {
    return "\"opcode\" must be a command name or an integer 0-65535";
  }
  c.opcode = *opcode;
  spec = d.byOpcode(*opcode);
  return {};
}

DecodedCommand failed(std::string error) { return DecodedCommand{std::nullopt, std::move(error)}; }

}  // namespace

std::optional<json> readJson(std::string_view text, std::string* error) {
  // Each open object's keys, innermost last: a key given twice would have one value silently
  // win. Past the depth limit nothing more is built, so nothing recurses that deep.
  std::vector<std::set<std::string>> keys;
  std::size_t open = 0;  // arrays and objects open
  std::string problem;
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    using Event = json::parse_event_t;
    if (!problem.empty()) {
      return false;
    }
    if (event == Event::object_start || event == Event::array_start) {
      if (++open > kMaxJsonDepth) {
        problem = "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
      }
      if (event == Event::object_start) {
        keys.emplace_back();
      }
    } else if (event == Event::object_end || event == Event::array_end) {
      --open;
      if (event == Event::object_end) {
        keys.pop_back();
      }
    } else if (event == Event::key && !keys.back().insert(parsed.get<std::string>()).second) {
      problem = "key " + parsed.dump(-1, ' ', false, json::error_handler_t::replace) +
                " given twice in one object";
    }
    return problem.empty();
  };
  try {
    json j = json::parse(text.begin(), text.end(), check);
    if (problem.empty()) {
      return j;
    }
    *error = "not accepted JSON: " + problem;
  } catch (const json::exception& e) {
    // A syntax error or a number beyond the doubles: "[json.exception.parse_error.101] parse
    // error at line 1, …", "[json.exception.out_of_range.406] number overflow …". Keep the
    // text after the bracket.
    const std::string what = e.what();
    const std::size_t at = what.find("] ");
    *error = "not JSON: " + (at == std::string::npos ? what : what.substr(at + 2));
  }
  return std::nullopt;
}

std::string ArgumentSpec::rangeText() const {
  if (!min && !max) {
    return "any finite number";
  }
  return std::string(min && !min_exclusive ? "[" : "(") + (min ? number(*min) : "-inf") + ", " +
         (max ? number(*max) : "inf") + (max && !max_exclusive ? "]" : ")");
}

std::optional<Dictionary> Dictionary::parse(std::string_view text, std::string* error) {
  const auto fail = [error](const std::string& e) {
    *error = "dictionary: " + e;
    return std::nullopt;
  };
  if (text.size() > kMaxDictionary) {
    return fail("larger than " + std::to_string(kMaxDictionary) + " bytes");
  }
  std::string parseError;
  const std::optional<json> root = readJson(text, &parseError);
  if (!root) {
    return fail(parseError);
  }
  if (!root->is_object() || !root->contains("commands") || !(*root)["commands"].is_array() ||
      (*root)["commands"].empty() || (*root)["commands"].size() > kMaxCommands) {
    return fail("needs an object with a non-empty list \"commands\" (at most " +
                std::to_string(kMaxCommands) + ")");
  }
  Dictionary d;
  for (const json& c : (*root)["commands"]) {
    CommandSpec spec;
    if (std::string e = parseCommand(c, spec); !e.empty()) {
      return fail(e);
    }
    if (d.byName(spec.name) != nullptr || d.byOpcode(spec.opcode) != nullptr) {
      return fail(spec.name + ": name or opcode " + std::to_string(spec.opcode) + " given twice");
    }
    d.commands_.push_back(spec);
  }
  if (root->contains("events")) {
    if (std::string e = parseEvents((*root)["events"], d.events_); !e.empty()) {
      return fail(e);
    }
  }
  d.text_ = std::string(text);
  return d;
}

const CommandSpec* Dictionary::byName(std::string_view name) const {
  for (const CommandSpec& c : commands_) {
    if (c.name == name) {
      return &c;
    }
  }
  return nullptr;
}

const CommandSpec* Dictionary::byOpcode(std::uint16_t opcode) const {
  for (const CommandSpec& c : commands_) {
    if (c.opcode == opcode) {
      return &c;
    }
  }
  return nullptr;
}

const EventSpec* Dictionary::event(std::uint16_t id) const {
  for (const EventSpec& e : events_) {
    if (e.id == id) {
      return &e;
    }
  }
  return nullptr;
}

std::string Dictionary::commandNames() const {
  std::string names;
  for (const CommandSpec& c : commands_) {
    names += (names.empty() ? "" : ", ") + c.name;
  }
  return names;
}

DecodedCommand decodeCommand(std::string_view body, const Dictionary& dictionary) {
  if (body.size() > kMaxCommandBody) {
    return failed("a command body is at most " + std::to_string(kMaxCommandBody) + " bytes");
  }
  std::string error;
  const std::optional<json> root = readJson(body, &error);
  if (!root) {
    return failed(error);
  }
  if (!root->is_object()) {
    return failed("a command is a JSON object {\"opcode\": …, \"args\": …}");
  }
  for (const auto& item : root->items()) {
    if (item.key() != "opcode" && item.key() != "args") {
      return failed("unknown field \"" + item.key() + "\"; a command has opcode and args");
    }
  }
  if (!root->contains("opcode")) {
    return failed("a command needs \"opcode\" (a name or a number)");
  }
  CommandIn command;
  const CommandSpec* spec = nullptr;
  if (std::string e = opcodeOf((*root)["opcode"], dictionary, command, spec); !e.empty()) {
    return failed(e);
  }
  const json args = root->contains("args") ? (*root)["args"] : json::object();
  if (args.is_array()) {
    error = rawArguments(args, command);
  } else if (spec == nullptr) {
    error = "opcode " + std::to_string(command.opcode) +
            " is not in the dictionary: give \"args\" as a list of raw values";
  } else {
    error = namedArguments(*spec, args, command);
  }
  return error.empty() ? DecodedCommand{command, {}} : failed(error);
}

std::string statusName(CommandStatus status) {
  const char* name = dictionary::nameOf("command_statuses", static_cast<std::uint32_t>(status));
  return name != nullptr ? name : "STATUS_" + std::to_string(static_cast<unsigned>(status));
}

namespace {

std::string badArgumentReason(const CommandResponse& r, const CommandIn* sent,
                              const CommandSpec* spec) {
  if (r.argument >= kCommandArgs) {
    return "the FSW rejected an argument without naming it (index " + std::to_string(r.argument) +
           ")";
  }
  const ArgumentSpec* a =
      spec != nullptr && r.argument < spec->args.size() ? &spec->args[r.argument] : nullptr;
  std::string reason = "the FSW rejected " + (a != nullptr ? a->name : "argument") + " (index " +
                       std::to_string(r.argument);
  if (sent != nullptr) {
    reason += ", value " + number(sent->args[r.argument]) +
              (a != nullptr && !a->unit.empty() ? " " + a->unit : "");
  }
  reason += ")";
  if (a != nullptr) {
    reason += "; the dictionary allows " + a->rangeText();
  }
  return reason;
}

std::string reasonOf(const CommandResponse& r, const CommandIn* sent, const CommandSpec* spec) {
  const std::string name = spec != nullptr ? spec->name : "opcode " + std::to_string(r.opcode);
  switch (r.status) {
    case CommandStatus::Ok:
      return {};
    case CommandStatus::UnknownOpcode:
      return "the FSW does not know opcode " + std::to_string(r.opcode);
    case CommandStatus::BadArgument:
      return badArgumentReason(r, sent, spec);
    case CommandStatus::Refused:
      return "the FSW refused " + name + " in its present state";
    case CommandStatus::Duplicate:
      return "sequence number " + std::to_string(r.seq) + " was already answered";
  }
  return "status " + std::to_string(static_cast<unsigned>(r.status)) + " is not in the ICD";
}

}  // namespace

json responseJson(const CommandResponse& r, const CommandIn* sent, const Dictionary& d) {
  const CommandSpec* spec = d.byOpcode(r.opcode);
  json j = {{"seq", r.seq},
            {"opcode", r.opcode},
            {"name", spec != nullptr ? json(spec->name) : json()},
            {"status", statusName(r.status)},
            {"argument", json()},
            {"reason", json()},
            {"run", r.run},
            {"step", r.step}};
  if (r.status == CommandStatus::BadArgument && r.argument < kCommandArgs) {
    j["argument"] = spec != nullptr && r.argument < spec->args.size()
                        ? json(spec->args[r.argument].name)
                        : json(r.argument);
  }
  if (const std::string reason = reasonOf(r, sent, spec); !reason.empty()) {
    j["reason"] = reason;
  }
  return j;
}

json commandJson(const CommandIn& c, const Dictionary& d) {
  const CommandSpec* spec = d.byOpcode(c.opcode);
  json j = {{"seq", c.seq}, {"opcode", c.opcode}};
  if (spec == nullptr) {
    j["name"] = nullptr;
    j["args"] = c.args;
    return j;
  }
  j["name"] = spec->name;
  json args = json::object();
  for (std::size_t i = 0; i < spec->args.size(); ++i) {
    const ArgumentSpec& a = spec->args[i];
    args[a.name] = c.args[i];
    if (!degreeForm(a.unit).empty()) {
      args[a.name + "_deg"] = c.args[i] * kDegPerRad;
    }
  }
  j["args"] = args;
  return j;
}

}  // namespace acs::ground
