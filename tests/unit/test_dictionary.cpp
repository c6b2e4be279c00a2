// The dictionary against the code it describes: one channel per Telemetry field, ranges that
// are the dispatcher's own boundaries, severities that the event log stamps, names that
// resolve; and acs-dictionary's JSON export, parsed, listing every opcode and event id.
#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <regex>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "acs/commands.hpp"
#include "acs/csm_gains.hpp"
#include "acs/csm_vehicle.hpp"
#include "acs/dictionary.hpp"
#include "acs/events.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

namespace dict = acs::dictionary;
using acs::CommandStatus;
using acs::EventId;
using nlohmann::json;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- Fields of an aggregate, counted: T{a, b, …} compiles up to the number of fields ----
struct AnyField {
  template <typename T>
  operator T() const;  // declared only: used in unevaluated contexts
};

template <typename T, typename... A>
constexpr auto bracesWith(int) -> decltype(T{A{}...}, true) {
  return true;
}
template <typename T, typename... A>
constexpr bool bracesWith(long) {
  return false;
}

template <typename T, typename... A>
constexpr std::size_t fieldCount() {
  if constexpr (bracesWith<T, A..., AnyField>(0)) {
    return fieldCount<T, A..., AnyField>();
  } else {
    return sizeof...(A);
  }
}

bool hasEnumeration(const char* name) {
  if (name == nullptr || std::strcmp(name, "commands") == 0) {
    return true;
  }
  for (const dict::NamedValue& v : dict::kNamedValues) {
    if (std::strcmp(v.enumeration, name) == 0) {
      return true;
    }
  }
  return false;
}

//! The enumerations' names, in the order they first appear.
std::vector<std::string> enumerationNames() {
  std::vector<std::string> names;
  for (const dict::NamedValue& v : dict::kNamedValues) {
    if (names.empty() || names.back() != v.enumeration) {
      names.emplace_back(v.enumeration);
    }
  }
  return names;
}

acs::CommandContext ready() {
  acs::CommandContext ctx;
  ctx.configured = true;
  ctx.state = acs::ModeState::Track;
  ctx.attitude_valid = true;
  ctx.has_target = true;
  ctx.has_jets = true;  // SET_JET_ENABLE's vehicle: its ranges are judged, not refused
  return ctx;
}

//! A value inside a range, away from its ends.
double inside(const dict::Range& r) {
  if (r.integer) {
    return r.min;
  }
  return std::isfinite(r.max) ? 0.5 * (r.min + r.max) : r.min + 1.0;
}

//! The dispatcher's answer to a command whose argument `index` is `value`, the others inside.
CommandStatus answer(const dict::CommandInfo& info, std::size_t index, double value,
                     std::uint8_t* argument) {
  acs::CommandIn c;
  c.opcode = static_cast<std::uint16_t>(info.opcode);
  for (std::size_t i = 0; i < info.arg_count; ++i) {
    c.args[i] = inside(info.args[i].range);
  }
  c.args[index] = value;
  acs::CommandDispatcher d;
  const acs::CommandResult r = d.dispatch(c, ready());
  *argument = r.response.argument;
  return r.response.status;
}

void checkAccepted(const dict::CommandInfo& info, std::size_t i, double value) {
  std::uint8_t argument = 0;
  ENUMS_EQUAL_INT(CommandStatus::Ok, answer(info, i, value, &argument));
}

void checkRejected(const dict::CommandInfo& info, std::size_t i, double value) {
  std::uint8_t argument = 0;
  ENUMS_EQUAL_INT(CommandStatus::BadArgument, answer(info, i, value, &argument));
  UNSIGNED_LONGS_EQUAL(i, argument);
}

struct ToolRun {
  std::string out;
  int status = -1;
};

ToolRun runTool(const std::string& args) {
  ToolRun run;
  const std::string cmd = std::string(ACS_DICTIONARY_TOOL) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  CHECK(pipe != nullptr);
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    run.out.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace

TEST_GROUP(Dictionary){};

TEST(Dictionary, TheFieldCounterCountsFields) {
  struct Three {
    int a = 0;
    acs::Vec3 b = acs::Vec3::Zero();
    double c = 0.0;
  };
  UNSIGNED_LONGS_EQUAL(3, (fieldCount<Three>()));
}

TEST(Dictionary, OneChannelPerTelemetryFieldWithUniqueNames) {
  UNSIGNED_LONGS_EQUAL(fieldCount<acs::Telemetry>(), dict::kChannels.size());
  std::set<std::string> names;
  for (const dict::ChannelInfo& c : dict::kChannels) {
    CHECK(names.insert(c.name).second);
    CHECK(std::strlen(c.meaning) > 0);
    CHECK(hasEnumeration(c.enumeration));
  }
}

TEST(Dictionary, EachEnumerationIsOneRunOfDistinctValues) {
  const std::vector<std::string> names = enumerationNames();
  CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
  for (const dict::NamedValue& a : dict::kNamedValues) {
    for (const dict::NamedValue& b : dict::kNamedValues) {
      const bool same = std::strcmp(a.enumeration, b.enumeration) == 0;
      CHECK(&a == &b || !same || (a.value != b.value && std::strcmp(a.name, b.name) != 0));
    }
  }
  // Every value of the flight enums has its name.
  for (std::uint32_t m = 0; m <= 2; ++m) {
    CHECK(dict::nameOf("modes", m) != nullptr);
  }
  for (std::uint32_t s = 0; s <= static_cast<std::uint32_t>(CommandStatus::Duplicate); ++s) {
    CHECK(dict::nameOf("command_statuses", s) != nullptr);
  }
  for (std::uint32_t s = 0; s <= static_cast<std::uint32_t>(acs::Severity::Fatal); ++s) {
    CHECK(dict::nameOf("severities", s) != nullptr);
  }
  for (std::uint32_t r = 0;
       r <= static_cast<std::uint32_t>(acs::StateRejectReason::CountOutOfRange); ++r) {
    CHECK(dict::nameOf("state_reject_reasons", r) != nullptr);
  }
  for (std::uint32_t r = 0; r <= static_cast<std::uint32_t>(acs::TargetRejectReason::AccelTooHigh);
       ++r) {
    CHECK(dict::nameOf("target_reject_reasons", r) != nullptr);
  }
  for (std::uint32_t l = 0; l <= static_cast<std::uint32_t>(acs::JetLaw::PhasePlaneWide); ++l) {
    CHECK(dict::nameOf("jet_laws", l) != nullptr);
  }
  STRCMP_EQUAL("WARNING_HI", dict::nameOf("severities", 4));
  CHECK(dict::nameOf("severities", 6) == nullptr);
}

TEST(Dictionary, CommandsNameTheirArgumentsAndNothingMore) {
  std::set<std::string> names;
  for (const dict::CommandInfo& c : dict::kCommands) {
    CHECK(names.insert(c.name).second);
    for (std::size_t i = 0; i < c.args.size(); ++i) {
      CHECK((i < c.arg_count) == (c.args[i].name != nullptr));
      CHECK(hasEnumeration(c.args[i].enumeration));
    }
  }
  // The opcodes the code knows are exactly the entries (also a static_assert in the header).
  for (std::uint32_t raw = 0; raw <= 0xFFFFU; ++raw) {
    CHECK(dict::isOpcode(static_cast<std::uint16_t>(raw)) == (raw < dict::kCommands.size()));
  }
}

TEST(Dictionary, EachRangeIsWhereTheDispatcherDrawsItsLine) {
  for (const dict::CommandInfo& c : dict::kCommands) {
    for (std::size_t i = 0; i < c.arg_count; ++i) {
      const dict::Range& r = c.args[i].range;
      if (r.min_exclusive) {
        checkRejected(c, i, r.min);
        checkAccepted(c, i, std::nextafter(r.min, kInf));
      } else {
        checkAccepted(c, i, r.min);
        checkRejected(c, i, std::nextafter(r.min, -kInf));
      }
      if (std::isfinite(r.max)) {
        checkAccepted(c, i, r.max);
        checkRejected(c, i, std::nextafter(r.max, kInf));
      } else {
        checkAccepted(c, i, std::numeric_limits<double>::max());
      }
      checkRejected(c, i, std::nan(""));
      checkRejected(c, i, kInf);
      if (r.integer) {
        checkRejected(c, i, r.min + 0.5);
      }
    }
    for (std::size_t i = c.arg_count; i < c.args.size(); ++i) {
      checkAccepted(c, i, 0.0);
      checkRejected(c, i, 1e-300);  // unused arguments must be zero
    }
    if (c.all_zero != nullptr) {  // valid although each zero is out of its range alone
      acs::CommandIn zeros;
      zeros.opcode = static_cast<std::uint16_t>(c.opcode);
      acs::CommandDispatcher d;
      ENUMS_EQUAL_INT(CommandStatus::Ok, d.dispatch(zeros, ready()).response.status);
    }
  }
}

TEST(Dictionary, EventsAreStampedWithTheirDictionarySeverity) {
  std::set<std::string> names;
  for (const dict::EventInfo& e : dict::kEvents) {
    CHECK(names.insert(e.name).second);
    for (const dict::ValueInfo& v : e.values) {
      CHECK(hasEnumeration(v.enumeration));
    }
    if (e.id == EventId::EventsLost) {
      continue;  // written by drain() only
    }
    acs::EventLog log;
    log.beginStep(1, 1);
    CHECK(log.raise(e.id, {}));
    static acs::EventBatch batch;
    UNSIGNED_LONGS_EQUAL(1, log.drain(batch).count);
    ENUMS_EQUAL_INT(e.severity, batch[0].severity);
  }
  CHECK(dict::eventInfo(EventId::StateRejected).throttled);
  CHECK(dict::eventInfo(EventId::TargetRejected).throttled);
}

namespace {

//! What the export must hold; json::at() throws on a missing key.
void checkExport(const json& j) {
  const json& commands = j.at("commands");
  UNSIGNED_LONGS_EQUAL(dict::kCommands.size(), commands.size());
  for (std::size_t i = 0; i < dict::kCommands.size(); ++i) {
    const dict::CommandInfo& c = dict::kCommands[i];
    UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(c.opcode), commands[i].at("opcode").get<unsigned>());
    STRCMP_EQUAL(c.name, commands[i].at("name").get<std::string>().c_str());
    const json& args = commands[i].at("arguments");
    UNSIGNED_LONGS_EQUAL(c.arg_count, args.size());
    for (std::size_t a = 0; a < c.arg_count; ++a) {
      STRCMP_EQUAL(c.args[a].name, args[a].at("name").get<std::string>().c_str());
      const json& max = args[a].at("range").at("max");
      if (std::isfinite(c.args[a].range.max)) {
        DOUBLES_EQUAL(c.args[a].range.max, max.get<double>(), 0.0);  // printed to round trip
      } else {
        CHECK(max.is_null());
      }
    }
  }
  const json& events = j.at("events");
  UNSIGNED_LONGS_EQUAL(static_cast<std::size_t>(EventId::Count), events.size());
  for (std::size_t i = 0; i < dict::kEvents.size(); ++i) {
    UNSIGNED_LONGS_EQUAL(i, events[i].at("id").get<unsigned>());
    STRCMP_EQUAL(dict::kEvents[i].name, events[i].at("name").get<std::string>().c_str());
    const std::size_t severity = static_cast<std::size_t>(dict::kEvents[i].severity);
    STRCMP_EQUAL(dict::nameOf("severities", static_cast<std::uint32_t>(severity)),
                 events[i].at("severity").get<std::string>().c_str());
  }
  const json& channels = j.at("telemetry");
  UNSIGNED_LONGS_EQUAL(dict::kChannels.size(), channels.size());
  for (std::size_t i = 0; i < dict::kChannels.size(); ++i) {
    STRCMP_EQUAL(dict::kChannels[i].name, channels[i].at("name").get<std::string>().c_str());
  }
  const std::vector<std::string> names = enumerationNames();
  UNSIGNED_LONGS_EQUAL(names.size(), j.at("enumerations").size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    STRCMP_EQUAL(names[i].c_str(), j.at("enumerations")[i].at("name").get<std::string>().c_str());
  }
  UNSIGNED_LONGS_EQUAL(acs::CommandLimits::kSeqWindow,
                       j.at("limits").at("seq_window").get<std::size_t>());
}

// ---- What a command's meaning says, against what it does ---------------------------------

template <typename T>
double numberOf(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(value));
  } else if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(value);
  } else {
    return std::numeric_limits<double>::quiet_NaN();  // a vector: not a counter
  }
}

//! Every integer channel's value in a telemetry sample, by the declaration's channel names.
std::vector<std::pair<std::string, double>> integerChannels(const acs::Telemetry& t) {
  std::vector<std::pair<std::string, double>> out;
#define ACS_TEST_CHANNEL(field, ...) out.emplace_back(#field, numberOf(t.field));
  ACS_DICTIONARY_CHANNELS(ACS_TEST_CHANNEL)
#undef ACS_TEST_CHANNEL
  return out;
}

acs::CommandIn commandOf(std::uint32_t seq, std::uint16_t opcode) {
  acs::CommandIn c;
  c.seq = seq;
  c.opcode = opcode;
  return c;
}

}  // namespace

TEST(Dictionary, TheExportParsesAndListsEveryOpcodeAndEvent) {
  const ToolRun run = runTool("");
  LONGS_EQUAL(0, run.status);
  try {
    checkExport(json::parse(run.out));
  } catch (const json::exception& e) {
    FAIL(e.what());
  }
}

TEST(Dictionary, TheExportIsTheSameEveryTime) {
  const ToolRun a = runTool("");
  const ToolRun b = runTool("");
  CHECK(!a.out.empty());
  CHECK(a.out == b.out);
}

TEST(Dictionary, TheExporterRejectsAnUnknownFlag) {
  const ToolRun run = runTool("--bogus");
  LONGS_EQUAL(2, run.status);
  CHECK(run.out.empty());
}

// Every counter CLEAR_COUNTERS zeroes, and only those, is named in its meaning: a DAP whose
// counters are all above one (jets fired, two samples and two targets rejected, two stale
// periods, two commands accepted) or one (a command rejected) is cleared in a period without a
// sample, which counts one stale period and fires no jet.
TEST(Dictionary, ClearCountersNamesEveryCounterItZeroes) {
  acs::CsmDapComponent dap;
  acs::ComponentConfig c;
  c.controller = acs::csm::controllerConfig(acs::ErrorKind::Manifold);
  c.reference = acs::csm::referenceConfig();
  c.reference.kind = acs::ReferenceKind::Step;
  CHECK(dap.configure(c) == acs::Status::Ok);
  acs::ImuSample s;
  s.valid = true;
  acs::TargetIn target;
  target.q_ND = acs::Quat(Eigen::AngleAxisd(0.5, acs::Vec3::UnitZ()));
  CHECK(dap.step(&s, &target).telemetry.jet_firings > 0);
  s.valid = false;
  acs::TargetIn bad_target = target;
  bad_target.q_ND.coeffs() *= 0.1;
  for (std::uint64_t k = 1; k <= 2; ++k) {
    s.step = k;
    dap.step(&s, &bad_target);
  }
  dap.step(nullptr, nullptr);
  const std::array<acs::CommandIn, 3> commands{commandOf(1, 0), commandOf(2, 0),
                                               commandOf(3, static_cast<std::uint16_t>(99))};
  const auto before = dap.step(nullptr, nullptr, commands.data(), commands.size()).telemetry;
  const acs::CommandIn clear = commandOf(4, static_cast<std::uint16_t>(acs::Opcode::ClearCounters));
  const auto after = dap.step(nullptr, nullptr, &clear, 1).telemetry;

  const std::string meaning =
      dict::kCommands[static_cast<std::size_t>(acs::Opcode::ClearCounters)].meaning;
  const auto was = integerChannels(before);
  const auto is = integerChannels(after);
  int cleared = 0;
  for (std::size_t i = 0; i < was.size(); ++i) {
    if (std::isnan(was[i].second)) {
      continue;
    }
    const bool zeroed = was[i].second > 0.0 && is[i].second < was[i].second;
    const bool named = std::regex_search(meaning, std::regex("\\b" + was[i].first + "\\b"));
    cleared += zeroed ? 1 : 0;
    if (zeroed != named) {
      FAIL((was[i].first + (zeroed ? " is zeroed but not named" : " is named but not zeroed") +
            " in CLEAR_COUNTERS's meaning")
               .c_str());
    }
  }
  LONGS_EQUAL(6, cleared);  // the five counters of every vehicle and the csm's jet_firings
}
