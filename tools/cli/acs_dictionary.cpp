// acs-dictionary: the operations dictionary of the flight code (commands, telemetry channels,
// events and the enumerations they name) as JSON, in the order of its tables: the ground's
// expansion of the declaration (acs/dictionary.hpp, library acs_dictionary_text).
#include <cmath>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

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

Json dictionary() {
  const Json limits{{"seq_window", acs::CommandLimits::kSeqWindow},
                    {"event_ring", acs::EventLimits::kRingSize},
                    {"events_per_step", acs::EventLimits::kPerStep},
                    {"throttle_every", acs::EventLimits::kThrottleEvery},
                    {"command_args", acs::kCommandArgs},
                    {"event_values", acs::kEventValues}};
  return Json{
      {"format_version", kFormatVersion},           {"limits", limits},
      {"commands", list(dict::kCommands, command)}, {"telemetry", list(dict::kChannels, channel)},
      {"events", list(dict::kEvents, event)},       {"enumerations", enumerations()}};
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
  if (const auto rc = acs::tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }

  const std::string json = dictionary().dump(2) + "\n";

  if (out.empty()) {
    std::cout << json;
    return std::cout.flush() ? acs::tools::exit_code::kOk : acs::tools::exit_code::kFailure;
  }
  acs::tools::OutputFile file(out);
  file.stream() << json;
  if (!file.commit()) {
    std::cerr << "acs-dictionary: " << file.error() << "\n";
    return acs::tools::exit_code::kFailure;
  }
  return acs::tools::exit_code::kOk;
}
