// acs-dictionary: the operations dictionary of the flight code (commands, telemetry channels,
// events and the enumerations they name) as JSON, in the order of its tables, or one of its
// tables as Markdown for the docs: the ground's expansion of the declaration
// (acs/dictionary.hpp, library acs_dictionary_text); likewise the bus's IDL and each message's
// fields (acs/bus/message_text.hpp, library acs_message_text).
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "acs/bus/message_text.hpp"
#include "acs/dictionary.hpp"
#include "exit_codes.hpp"
#include "options.hpp"
#include "output.hpp"

namespace dict = acs::dictionary;
using Json = nlohmann::ordered_json;  // keys in insertion order: the same bytes every time

namespace {

constexpr int kFormatVersion = 1;

Json text(const char* s) { return s == nullptr ? Json(nullptr) : Json(s); }

Json range(const dict::Range& r) {
  return Json{{"min", r.min},
              {"max", std::isfinite(r.max) ? Json(r.max) : Json(nullptr)},
              {"min_exclusive", r.min_exclusive},
              {"integer", r.integer}};
}

Json command(const dict::CommandInfo& c) {
  Json args = Json::array();
  for (std::size_t i = 0; i < c.arg_count; ++i) {
    const dict::ArgumentInfo& a = c.args[i];
    args.push_back(Json{{"index", i},
                        {"name", a.name},
                        {"unit", a.unit},
                        {"range", range(a.range)},
                        {"enumeration", text(a.enumeration)},
                        {"meaning", a.meaning}});
  }
  return Json{{"opcode", static_cast<unsigned>(c.opcode)},
              {"name", c.name},
              {"meaning", c.meaning},
              {"refused_when", c.refused_when},
              {"arguments", args},
              {"all_zero", text(c.all_zero)}};
}

Json channel(const dict::ChannelInfo& c) {
  return Json{{"name", c.name},
              {"type", c.type},
              {"unit", c.unit},
              {"enumeration", text(c.enumeration)},
              {"meaning", c.meaning}};
}

Json event(const dict::EventInfo& e) {
  Json values = Json::array();
  for (std::size_t i = 0; i < e.values.size(); ++i) {
    const dict::ValueInfo& v = e.values[i];
    if (v.name != nullptr) {
      values.push_back(Json{{"index", i},
                            {"name", v.name},
                            {"unit", v.unit},
                            {"enumeration", text(v.enumeration)},
                            {"meaning", v.meaning}});
    }
  }
  return Json{{"id", static_cast<unsigned>(e.id)},
              {"name", e.name},
              {"severity", dict::nameOf("severities", static_cast<std::uint32_t>(e.severity))},
              {"throttled", e.throttled},
              {"meaning", e.meaning},
              {"values", values}};
}

//! The named values grouped by enumeration, in the table's order.
Json enumerations() {
  Json out = Json::array();
  for (const dict::NamedValue& v : dict::kNamedValues) {
    if (out.empty() || out.back()["name"] != v.enumeration) {
      out.push_back(Json{{"name", v.enumeration}, {"values", Json::array()}});
    }
    out.back()["values"].push_back(
        Json{{"value", v.value}, {"name", v.name}, {"meaning", v.meaning}});
  }
  return out;
}

template <typename Table, typename Convert>
Json list(const Table& table, Convert convert) {
  Json out = Json::array();
  for (const auto& entry : table) {
    out.push_back(convert(entry));
  }
  return out;
}

Json limits() {
  return Json{{"seq_window", acs::CommandLimits::kSeqWindow},
              {"event_ring", acs::EventLimits::kRingSize},
              {"events_per_step", acs::EventLimits::kPerStep},
              {"throttle_every", acs::EventLimits::kThrottleEvery},
              {"command_args", acs::kCommandArgs},
              {"event_values", acs::kEventValues}};
}

Json dictionary() {
  return Json{
      {"format_version", kFormatVersion},           {"limits", limits()},
      {"commands", list(dict::kCommands, command)}, {"telemetry", list(dict::kChannels, channel)},
      {"events", list(dict::kEvents, event)},       {"enumerations", enumerations()}};
}

// ---- Markdown: one table of the JSON above per section, for the docs -------------------------

//! A table cell: "|" escaped, "—" for an empty one.
std::string cell(const std::string& s) {
  if (s.empty()) {
    return "—";
  }
  std::string out;
  for (const char c : s) {
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  }
  return out;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

//! "[min, max]", "(min, max]" or "(min, ∞)".
std::string interval(const Json& r) {
  const std::string low = (r["min_exclusive"].get<bool>() ? "(" : "[") + number(r["min"]);
  return low + ", " + (r["max"].is_null() ? "∞)" : number(r["max"]) + "]");
}

//! The items of `list`, each written by `item`, joined by "; ".
template <typename Item>
std::string joined(const Json& list, Item item) {
  std::string out;
  for (const Json& x : list) {
    out += (out.empty() ? "" : "; ") + item(x);
  }
  return out;
}

std::string withEnumeration(const Json& x, const std::string& text) {
  return x["enumeration"].is_null() ? text
                                    : text + " (" + x["enumeration"].get<std::string>() + ")";
}

std::string row(std::initializer_list<std::string> cells) {
  std::string out = "|";
  for (const std::string& c : cells) {
    out += " " + cell(c) + " |";
  }
  return out + "\n";
}

std::string header(std::initializer_list<std::string> names) {
  std::string out = row(names);
  out += "|";
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += "---|";
  }
  return out + "\n";
}

std::string code(const Json& name) { return "`" + name.get<std::string>() + "`"; }

std::string commandsTable(const Json& d) {
  std::string out =
      header({"opcode", "name", "arguments (unit, range)", "refused when", "meaning"});
  for (const Json& c : d["commands"]) {
    std::string args = joined(c["arguments"], [](const Json& a) {
      if (!a["enumeration"].is_null()) {
        return withEnumeration(a, a["name"]);
      }
      const std::string unit = a["unit"];
      return a["name"].get<std::string>() + " (" + (unit.empty() ? "" : unit + ", ") +
             interval(a["range"]) + ")";
    });
    if (!c["all_zero"].is_null()) {
      args += "; all zero: " + c["all_zero"].get<std::string>();
    }
    out += row({c["opcode"].dump(), code(c["name"]), args, c["refused_when"], c["meaning"]});
  }
  return out;
}

std::string telemetryTable(const Json& d) {
  std::string out = header({"channel", "type", "unit", "meaning"});
  for (const Json& t : d["telemetry"]) {
    out += row({code(t["name"]), t["type"], t["unit"], withEnumeration(t, t["meaning"])});
  }
  return out;
}

std::string eventsTable(const Json& d) {
  std::string out = header({"id", "name", "severity", "values", "meaning"});
  for (const Json& e : d["events"]) {
    const std::string values = joined(e["values"], [](const Json& v) {
      const std::string unit = v["unit"];
      return v["name"].get<std::string>() + (unit.empty() ? "" : " [" + unit + "]");
    });
    const std::string severity =
        e["severity"].get<std::string>() + (e["throttled"].get<bool>() ? " (throttled)" : "");
    out += row({e["id"].dump(), code(e["name"]), severity, values, e["meaning"]});
  }
  return out;
}

std::string enumerationsTable(const Json& d) {
  std::string out = header({"enumeration", "value", "name", "meaning"});
  for (const Json& e : d["enumerations"]) {
    for (const Json& v : e["values"]) {
      out += row({e["name"], v["value"].dump(), code(v["name"]), v["meaning"]});
    }
  }
  return out;
}

std::string limitsTable(const Json& d) {
  std::string out = header({"limit", "value"});
  for (const auto& [name, value] : d["limits"].items()) {
    out += row({"`" + name + "`", value.dump()});
  }
  return out;
}

//! The mode transition table of the flight code (acs/modes.hpp), with the ground's words.
std::string modesTable(const Json& /*dictionary*/) {
  std::string out = header({"from", "event", "to", "refused when", "what happens"});
  for (std::size_t s = 0; s < acs::kModeStates; ++s) {
    for (std::size_t e = 0; e < acs::kModeEvents; ++e) {
      const acs::ModeRule r =
          acs::modeRule(static_cast<acs::ModeState>(s), static_cast<acs::ModeEvent>(e));
      const bool command = e <= static_cast<std::size_t>(acs::ModeEvent::SlewTo);
      const auto state = [](std::size_t i) {
        return "`" + std::string(dict::kModeStateNames[i]) + "`";
      };
      out += row({state(s), "`" + std::string(dict::kModeEventNames[e]) + "`",
                  state(static_cast<std::size_t>(r.to)),
                  command ? dict::kModeGuardTexts[static_cast<std::size_t>(r.refused)] : "",
                  dict::kModeActionMeanings[static_cast<std::size_t>(r.action)]});
    }
  }
  return out;
}

//! A message's fields (acs::bus::wireMessages, from the declaration of the messages).
std::string fieldsTable(const acs::bus::MessageText& m) {
  std::string out = header({"field", "IDL type", "unit", "meaning"});
  for (const acs::bus::FieldText& f : m.fields) {
    const std::string type =
        f.idl_type + (f.length > 0 ? "[" + std::to_string(f.length) + "]" : "");
    const std::string meaning =
        std::string(f.meaning) +
        (f.enumeration != nullptr ? std::string(" (") + f.enumeration + ")" : "") +
        (f.wire_only ? "; on the wire only, set by the bus" : "");
    out += row({"`" + f.name + "`", "`" + type + "`", f.unit, meaning});
  }
  return out;
}

//! The bus's IDL as generated at build time (acs-idl), in a fenced block.
std::string idlBlock() { return "```idl\n" + acs::bus::idlText() + "```\n"; }

using TableWriter = std::function<std::string(const Json&)>;

//! The dictionary's tables, the IDL ("idl") and each message's fields (by its IDL type).
std::map<std::string, TableWriter> tables() {
  std::map<std::string, TableWriter> t{{"commands", commandsTable},
                                       {"telemetry", telemetryTable},
                                       {"events", eventsTable},
                                       {"enumerations", enumerationsTable},
                                       {"limits", limitsTable},
                                       {"modes", modesTable},
                                       {"idl", [](const Json&) { return idlBlock(); }}};
  for (const acs::bus::MessageText& m : acs::bus::wireMessages()) {
    t.emplace(m.idl_type, [&m](const Json&) { return fieldsTable(m); });
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Prints the operations dictionary of the flight code as JSON: each command with its "
      "arguments' names, units and ranges, each telemetry channel, each event with its "
      "severity and the meaning of its values, and the enumerations they name."};
  app.name("acs-dictionary");
  std::string out;
  app.add_option("--out", out, "Write the JSON to FILE instead of standard output")
      ->type_name("FILE");
  std::string table;
  const std::map<std::string, TableWriter> kTables = tables();
  app.add_option(
         "--markdown", table,
         "Print one table as Markdown instead of the JSON: commands, telemetry, events, "
         "enumerations, limits, modes (the mode transition table), idl (the bus's IDL) or a "
         "message's IDL type (its fields: AttitudeState, AcsTelemetry, RunConfig, ...); the "
         "docs' generated tables, tools/doc-tables")
      ->type_name("TABLE")
      ->check(CLI::IsMember(kTables));
  if (const auto rc = acs::tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }

  const std::string text =
      table.empty() ? dictionary().dump(2) + "\n" : kTables.at(table)(dictionary());

  if (out.empty()) {
    std::cout << text;
    return std::cout.flush() ? acs::tools::exit_code::kOk : acs::tools::exit_code::kFailure;
  }
  acs::tools::OutputFile file(out);
  file.stream() << text;
  if (!file.commit()) {
    std::cerr << "acs-dictionary: " << file.error() << "\n";
    return acs::tools::exit_code::kFailure;
  }
  return acs::tools::exit_code::kOk;
}
