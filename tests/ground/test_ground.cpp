// The console's units without a network and without Fast DDS: the JSON command decoder, the
// dictionary, the response texts, the JSON forms and their schemas, the MCAP writer and
// reader, and the Feed's history.
// Expected values come from closed forms or the ICD, never from the code under test.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "acs/ground/access.hpp"
#include "acs/ground/command.hpp"
#include "acs/ground/command_tracker.hpp"
#include "acs/ground/feed.hpp"
#include "acs/ground/history.hpp"
#include "acs/ground/json.hpp"
#include "acs/ground/mcap.hpp"
#include "acs/ground/page_files.hpp"
#include "acs/ground/replay.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen and the STL
// clang-format on

using namespace acs;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::uint64_t bitsOf(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
ground::Dictionary flightDictionary() {
  std::ifstream in(ACS_DICTIONARY_JSON);
  std::stringstream s;
  s << in.rdbuf();
  std::string error;
  const auto d = ground::Dictionary::parse(s.str(), &error);
  if (!d) {
    FAIL(error.c_str());
  }
  return *d;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
#define CHECK_CONTAINS(text, part) \
  CHECK_TEXT(contains(text, part), ("\"" + std::string(text) + "\" lacks \"" + part + "\"").c_str())

// The tables built on first use (schemas), built before any test so that
// CppUTest's leak check does not count them against the first test that uses them.
const bool kTablesBuilt = [] {
  for (const ground::Topic& t : ground::kGroundTopics) {
    (void)ground::jsonSchema(t.id);
  }
  return true;
}();

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("acs_ground_test_" + std::to_string(::getpid()) + name);
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// MCAP's little-endian fields, written here from the spec (https://mcap.dev/spec), not
// with the code under test.
template <class T>
std::string le(T v) {
  std::string out;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFFU));
  }
  return out;
}
std::uint64_t le64At(const std::string& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  }
  return v;
}
std::string mcapString(const std::string& s) {
  return le<std::uint32_t>(static_cast<std::uint32_t>(s.size())) + s;
}
std::string mcapRecord(std::uint8_t opcode, const std::string& content) {
  return std::string(1, static_cast<char>(opcode)) + le<std::uint64_t>(content.size()) + content;
}
const std::string kMagic("\x89MCAP0\r\n", 8);
// The end of a file: the footer is 1 + 8 + 20 bytes, then the 8 of the magic.
constexpr std::size_t kFooterFromEnd = 8 + 29;

//! A recording by our writer of the messages {"k":1}, {"k":2} ... on one channel acs/a.
void writeSample(const fs::path& path, int messages) {
  ground::McapWriter w(path, "test");
  CHECK_TEXT(w.ok(), w.error().c_str());
  const auto c = w.addChannel(w.addSchema("T", R"({"type":"object"})"), "acs/a");
  for (int i = 1; i <= messages; ++i) {
    w.write(c, static_cast<std::uint64_t>(i), 0, "{\"k\":" + std::to_string(i) + "}");
  }
  CHECK(w.close());
}

//! Reads every message; returns how many.
int readAll(ground::McapReader& r) {
  int n = 0;
  while (r.next()) {
    ++n;
  }
  return n;
}

}  // namespace

// ---- Command decoder ------------------------------------------------------------------------

TEST_GROUP(GroundDecoder) { ground::Dictionary d = flightDictionary(); };

TEST(GroundDecoder, NamedArgumentsInDegreesAreConvertedOnce) {
  const auto r = ground::decodeCommand(
      R"({"opcode":"SLEW_TO","args":{"roll":{"value":30,"unit":"deg"},"pitch":0.25,)"
      R"("yaw":{"value":-40,"unit":"deg"},"rate":{"value":0.5,"unit":"deg/s"},)"
      R"("accel":{"value":0.05,"unit":"rad/s²"}}})",
      d);
  CHECK_TEXT(r.command.has_value(), r.error.c_str());
  // pi as acos(-1), computed here: the conversion must be x * pi / 180, nothing else.
  const double radPerDeg = std::acos(-1.0) / 180.0;
  UNSIGNED_LONGS_EQUAL(2, r.command->opcode);
  UNSIGNED_LONGLONGS_EQUAL(bitsOf(30 * radPerDeg), bitsOf(r.command->args[0]));
  UNSIGNED_LONGLONGS_EQUAL(bitsOf(0.25), bitsOf(r.command->args[1]));
  UNSIGNED_LONGLONGS_EQUAL(bitsOf(-40 * radPerDeg), bitsOf(r.command->args[2]));
  UNSIGNED_LONGLONGS_EQUAL(bitsOf(0.5 * radPerDeg), bitsOf(r.command->args[3]));
  UNSIGNED_LONGLONGS_EQUAL(bitsOf(0.05), bitsOf(r.command->args[4]));
  UNSIGNED_LONGLONGS_EQUAL(0, bitsOf(r.command->args[5]));
}

TEST(GroundDecoder, NumericOpcodesAndRawLists) {
  auto r = ground::decodeCommand(R"({"opcode":3,"args":{"k_q":2,"k_w":5}})", d);
  CHECK(r.command.has_value());
  UNSIGNED_LONGS_EQUAL(3, r.command->opcode);
  DOUBLES_EQUAL(5.0, r.command->args[1], 0.0);
  // An opcode the dictionary lacks goes out as given, for the FSW to answer UNKNOWN_OPCODE.
  r = ground::decodeCommand(R"({"opcode":65535,"args":[1,-2.5]})", d);
  CHECK(r.command.has_value());
  UNSIGNED_LONGS_EQUAL(65535, r.command->opcode);
  DOUBLES_EQUAL(-2.5, r.command->args[1], 0.0);
  DOUBLES_EQUAL(0.0, r.command->args[2], 0.0);
  r = ground::decodeCommand(R"({"opcode":"NOOP"})", d);
  CHECK(r.command.has_value());
  UNSIGNED_LONGS_EQUAL(0, r.command->opcode);
}

TEST(GroundDecoder, EveryBadBodyGetsItsOwnReason) {
  const struct {
    const char* body;
    const char* reason;
  } cases[] = {
      {"{\"opcode\":", "not JSON: parse error"},
      {"[1,2]", "a command is a JSON object"},
      {R"({"opcode":"NOOP","token":"x"})", "unknown field \"token\""},
      {R"({"args":[]})", "needs \"opcode\""},
      {R"({"opcode":"FLY"})", "\"FLY\" is not in the dictionary; known: NOOP, SET_MODE"},
      {R"({"opcode":65536})", "integer 0-65535"},
      {R"({"opcode":-1})", "integer 0-65535"},
      {R"({"opcode":1.5})", "integer 0-65535"},
      {R"({"opcode":77,"args":{"a":1}})",
       "opcode 77 is not in the dictionary: give \"args\" as a list"},
      {R"({"opcode":"SET_GAINS","args":{"k_q":1}})", "needs argument \"k_w\""},
      {R"({"opcode":"SET_GAINS","args":{"k_q":1,"k_w":2,"k_z":3}})",
       "no argument \"k_z\"; its arguments: k_q, k_w"},
      {R"({"opcode":"SET_GAINS","args":{"k_q":"1","k_w":2}})",
       "argument k_q must be a finite number"},
      {R"({"opcode":"SET_GAINS","args":{"k_q":{"value":1,"unit":"deg"},"k_w":2}})",
       "unit \"deg\" is not \"N·m/rad or 1/s²\""},
      {R"({"opcode":"SLEW_TO","args":{"roll":{"value":1,"unit":"furlong"}}})",
       "unit \"furlong\" is not rad or deg"},
      {R"({"opcode":"SLEW_TO","args":{"roll":{"value":1}}})",
       "an object must be {\"value\": x, \"unit\": rad or deg}"},
      {R"({"opcode":"SLEW_TO","args":{"roll":{"value":null,"unit":"deg"}}})",
       "\"value\" must be a finite number"},
      {R"({"opcode":"SLEW_TO","args":[1,2,3,4,5,6,7]})", "at most 6 numbers"},
      {R"({"opcode":"SLEW_TO","args":[1,"x"]})", "\"args\"[1] must be a finite number"},
      {R"({"opcode":"SLEW_TO","args":"roll"})",
       "must be an object naming roll, pitch, yaw, rate, accel"},
      // JSON has no infinity; a literal beyond the doubles is refused, not sent as inf.
      {R"({"opcode":"SET_GAINS","args":{"k_q":1e999,"k_w":1}})", "not JSON: number overflow"},
      // One value of a key given twice would silently win: neither is taken.
      {R"({"opcode":"SET_MODE","opcode":"NOOP"})", "key \"opcode\" given twice in one object"},
      {R"({"opcode":"SET_GAINS","args":{"k_q":1,"k_w":2,"k_q":3}})", "key \"k_q\" given twice"},
  };
  for (const auto& c : cases) {
    const auto r = ground::decodeCommand(c.body, d);
    CHECK_TEXT(!r.command.has_value(), c.body);
    CHECK_CONTAINS(r.error, c.reason);
  }
}

TEST(GroundDecoder, JsonIsReadWithoutDuplicateKeysAndNoDeeperThanTheLimit) {
  const auto nested = [](std::size_t levels) {
    return std::string(levels, '[') + "1" + std::string(levels, ']');
  };
  std::string error;
  CHECK(ground::readJson(nested(ground::kMaxJsonDepth), &error).has_value());
  CHECK(!ground::readJson(nested(ground::kMaxJsonDepth + 1), &error).has_value());
  STRCMP_EQUAL("not accepted JSON: nested deeper than 64 levels", error.c_str());
  error.clear();
  CHECK(!ground::readJson(std::string(100000, '{'), &error).has_value());  // and no stack overflow
  CHECK(!error.empty());
  CHECK(!ground::readJson(nested(100000), &error).has_value());
  CHECK_CONTAINS(error, "nested deeper than 64 levels");
  // The same key in two objects is no duplicate.
  const auto ok = ground::readJson(R"({"a":{"x":1},"b":[{"x":2},{"x":3}],"x":4})", &error);
  CHECK(ok.has_value());
  LONGS_EQUAL(3, (*ok)["b"][1]["x"].get<int>());
  CHECK(!ground::readJson(R"([{"x":1,"y":{"x":2},"x":3}])", &error).has_value());
  CHECK_CONTAINS(error, "key \"x\" given twice");
}

TEST(GroundDecoder, OversizedBodiesAreRefusedBeforeParsing) {
  const std::string body = R"({"opcode":"NOOP","args":[)" + std::string(5000, ' ') + "]}";
  const auto r = ground::decodeCommand(body, d);
  CHECK(!r.command.has_value());
  CHECK_CONTAINS(r.error, "at most 4096 bytes");
}

// ---- Dictionary -----------------------------------------------------------------------------

TEST_GROUP(GroundDictionary){};

TEST(GroundDictionary, AcsDictionaryHasTheOpcodesOfTheFlightCode) {
  const ground::Dictionary d = flightDictionary();
  const std::pair<const char*, Opcode> opcodes[] = {{"NOOP", Opcode::Noop},
                                                    {"SET_MODE", Opcode::SetMode},
                                                    {"SLEW_TO", Opcode::SlewTo},
                                                    {"SET_GAINS", Opcode::SetGains},
                                                    {"SET_TORQUE_LIMIT", Opcode::SetTorqueLimit},
                                                    {"CLEAR_COUNTERS", Opcode::ClearCounters},
                                                    {"SET_JET_ENABLE", Opcode::SetJetEnable}};
  for (const auto& [name, opcode] : opcodes) {
    const ground::CommandSpec* c = d.byName(name);
    CHECK_TEXT(c != nullptr, name);
    UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(opcode), c->opcode);
  }
  STRCMP_EQUAL("(0, 1e+12]", d.byName("SET_GAINS")->args[0].rangeText().c_str());
}

TEST(GroundDictionary, RejectsWhatCannotBeADictionary) {
  const struct {
    const char* text;
    const char* reason;
  } cases[] = {
      {"{}", "non-empty list \"commands\""},
      {R"({"commands":[]})", "non-empty list \"commands\""},
      {R"({"commands":[{"name":"noop","opcode":0}]})", "upper-case"},
      {R"({"commands":[{"name":"A","opcode":70000}]})", "\"opcode\" must be an integer 0-65535"},
      {R"({"commands":[{"name":"A","opcode":1},{"name":"B","opcode":1}]})", "given twice"},
      {R"({"commands":[{"name":"A","opcode":1,"arguments":[{"name":"x"},{"name":"x"}]}]})",
       "argument x given twice"},
      {R"({"commands":[{"name":"A","opcode":1,"arguments":[{"name":"x","range":{"min":2,"max":1}}]}]})",
       "min is above max"},
      {R"({"commands":[{"name":"A","opcode":1,"arguments":[{"name":"x","range":[0,1]}]}]})",
       "\"range\" must be an object"},
      {R"({"commands":[{"name":"A","opcode":1,"arguments":[1,2,3,4,5,6,7]}]})", "at most 6"},
      {R"({"commands":[{"name":"A","opcode":1}],"events":[{"id":-1,"name":"x"}]})",
       "an event needs"},
  };
  for (const auto& c : cases) {
    std::string error;
    CHECK_TEXT(!ground::Dictionary::parse(c.text, &error).has_value(), c.text);
    CHECK_CONTAINS(error, c.reason);
  }
}

// ---- Responses ------------------------------------------------------------------------------

TEST_GROUP(GroundResponse) { ground::Dictionary d = flightDictionary(); };

TEST(GroundResponse, BadArgumentIsNamedWithItsValueAndRange) {
  CommandIn sent;
  sent.seq = 12;
  sent.opcode = static_cast<std::uint16_t>(Opcode::SetGains);
  sent.args[0] = -1.0;
  const CommandResponse r{3, 40, 12, sent.opcode, CommandStatus::BadArgument, 0};
  const json j = ground::responseJson(r, &sent, d);
  STRCMP_EQUAL("BAD_ARGUMENT", j["status"].get<std::string>().c_str());
  STRCMP_EQUAL("SET_GAINS", j["name"].get<std::string>().c_str());
  STRCMP_EQUAL("k_q", j["argument"].get<std::string>().c_str());
  CHECK_CONTAINS(j["reason"].get<std::string>(),
                 "rejected k_q (index 0, value -1 N·m/rad or 1/s²)");
  CHECK_CONTAINS(j["reason"].get<std::string>(), "allows (0, 1e+12]");
}

TEST(GroundResponse, OkHasNoReasonAndUnknownStatusesAreNamed) {
  const CommandResponse ok{1, 2, 3, 0, CommandStatus::Ok, kNoArgument};
  const json j = ground::responseJson(ok, nullptr, d);
  STRCMP_EQUAL("OK", j["status"].get<std::string>().c_str());
  CHECK(j["reason"].is_null());
  CHECK(j["argument"].is_null());
  const CommandResponse odd{1, 2, 3, 0, static_cast<CommandStatus>(9), kNoArgument};
  STRCMP_EQUAL("STATUS_9",
               ground::responseJson(odd, nullptr, d)["status"].get<std::string>().c_str());
  const CommandResponse dup{1, 2, 44, 0, CommandStatus::Duplicate, kNoArgument};
  CHECK_CONTAINS(ground::responseJson(dup, nullptr, d)["reason"].get<std::string>(),
                 "sequence number 44 was already answered");
}

// ---- JSON forms -----------------------------------------------------------------------------

TEST_GROUP(GroundJson) { ground::Dictionary d = flightDictionary(); };

TEST(GroundJson, EveryFieldOfEveryTypeIsInItsSchemaAndNoOther) {
  const json forms[] = {
      ground::toJson(StateIn{}),     ground::toJson(TorqueOut{}), ground::toJson(TargetIn{}),
      ground::toJson(Telemetry{}),   ground::toJson(CommandIn{}), ground::toJson(CommandResponse{}),
      ground::toJson(EventRecord{}), ground::toJson(ImuSample{}), ground::toJson(JetCommand{})};
  static_assert(std::size(forms) == ground::kGroundTopics.size(), "one form per ground topic");
  for (const ground::Topic& t : ground::kGroundTopics) {
    const json schema = json::parse(ground::jsonSchema(t.id));
    const json& form = forms[static_cast<std::size_t>(t.id)];
    UNSIGNED_LONGS_EQUAL(form.size(), schema["required"].size());
    for (const auto& item : form.items()) {
      CHECK_TEXT(schema["properties"].contains(item.key()), item.key().c_str());
    }
  }
}

TEST(GroundJson, ThePageGetsEulerAnglesOfTheQuaternionInDegrees) {
  // A rotation of 30 deg about z: yaw 30, roll and pitch 0 (3-2-1, closed form).
  const double half = 15.0 * std::acos(-1.0) / 180.0;
  StateIn s;
  s.q_NB = Quat(std::cos(half), 0.0, 0.0, std::sin(half));
  s.omega_BN_B = Vec3(std::acos(-1.0), 0.0, 0.0);  // pi rad/s = 180 deg/s
  json m = ground::toJson(s);
  ground::Annotator(d).annotate(ground::TopicId::State, m);
  DOUBLES_EQUAL(30.0, m["page"]["euler321_deg"]["yaw"].get<double>(), 1e-12);
  DOUBLES_EQUAL(0.0, m["page"]["euler321_deg"]["roll"].get<double>(), 1e-12);
  DOUBLES_EQUAL(180.0, m["page"]["omega_deg_s"]["x"].get<double>(), 1e-12);
  // A quaternion that is no attitude gets no angles, and nothing throws.
  json bad = ground::toJson(s);
  bad["q_NB"]["w"] = 5.0;
  ground::Annotator(d).annotate(ground::TopicId::State, bad);
  CHECK(!bad["page"].contains("euler321_deg"));
  json junk = {{"q_NB", "text"}, {"omega_BN_B", {1, 2}}};
  ground::Annotator(d).annotate(ground::TopicId::State, junk);
  CHECK(junk["page"].empty());
}

TEST(GroundJson, TheCsmCountsAreSignedIntegersAndItsValidityABoolean) {
  const json imu = json::parse(ground::jsonSchema(ground::TopicId::Imu));
  STRCMP_EQUAL("boolean", imu["properties"]["valid"]["type"].get<std::string>().c_str());
  STRCMP_EQUAL("integer", imu["properties"]["mga_cnt"]["type"].get<std::string>().c_str());
  CHECK(!imu["properties"]["mga_cnt"].contains("minimum"));  // counts go negative
  const json jets = json::parse(ground::jsonSchema(ground::TopicId::Jets));
  LONGS_EQUAL(16, jets["properties"]["on_ticks"]["minItems"].get<int>());
}

TEST(GroundJson, ThePageGetsTheGimbalAnglesAndTheBallsAttitudeOfTheCounts) {
  // MGA of 2731 counts of 2^-15 rev, the others 0: q_PB is that rotation about z alone.
  ImuSample s;
  s.mga_cnt = 2731;
  s.oga_cnt = -100;
  s.valid = true;
  json m = ground::toJson(s);
  ground::Annotator(d).annotate(ground::TopicId::Imu, m);
  const double pi = std::acos(-1.0);
  const double mga = 2731.0 * 2.0 * pi / 32768.0;
  DOUBLES_EQUAL(mga * 180.0 / pi, m["page"]["gimbal_deg"]["middle"].get<double>(), 1e-12);
  DOUBLES_EQUAL(-100.0 * 360.0 / 32768.0, m["page"]["gimbal_deg"]["outer"].get<double>(), 1e-12);
  CHECK(m["page"]["imu_valid"].get<bool>());
  // R(q_PB) e_x of Rz(mga)·Rx(outer): (cos mga, sin mga, 0) in either order of the rotations.
  const json& q = m["page"]["q_PB"];
  const Quat q_PB(q["w"].get<double>(), q["x"].get<double>(), q["y"].get<double>(),
                  q["z"].get<double>());
  const Vec3 nose = q_PB * Vec3::UnitX();
  DOUBLES_EQUAL(std::cos(mga), nose.x(), 1e-12);
  DOUBLES_EQUAL(std::sin(mga), nose.y(), 1e-12);
  DOUBLES_EQUAL(0.0, nose.z(), 1e-12);
  // The platform lost: valid false, no angles and no ball attitude.
  ImuSample lost;
  json l = ground::toJson(lost);
  ground::Annotator(d).annotate(ground::TopicId::Imu, l);
  CHECK(!l["page"]["imu_valid"].get<bool>());
  CHECK(!l["page"].contains("gimbal_deg"));
  CHECK(!l["page"].contains("q_PB"));
}

TEST(GroundJson, ThePageGetsTheJetsLitAndThePropellantOfTheirRun) {
  ground::Annotator a(d);
  JetCommand j;
  j.run = 4;
  j.on_ticks[0] = 160;  // A1 the whole period
  j.on_ticks[10] = 23;  // C3 the shortest firing
  json first = ground::toJson(j);
  a.annotate(ground::TopicId::Jets, first);
  CHECK(first["page"]["lit"] == json::array({"A1", "C3"}));
  // 100 lbf at Isp 290 s: ṁ = 444.8 / (290 · 9.80665) kg/s, for 183 ticks of 0.625 ms.
  const double period_kg = 183 * 0.000625 * 444.8 / (290.0 * 9.80665);
  DOUBLES_EQUAL(period_kg, first["page"]["propellant_kg"].get<double>(), 1e-15);
  json second = ground::toJson(j);
  a.annotate(ground::TopicId::Jets, second);
  DOUBLES_EQUAL(2 * period_kg, second["page"]["propellant_used_kg"].get<double>(), 1e-15);
  j.run = 5;  // a new run starts from none used
  json next = ground::toJson(j);
  a.annotate(ground::TopicId::Jets, next);
  DOUBLES_EQUAL(period_kg, next["page"]["propellant_used_kg"].get<double>(), 1e-15);
}

TEST(GroundJson, AnAcceptedSlewGivesTheCommandedAttitude) {
  ground::Annotator a(d);
  CommandIn c;
  c.seq = 5;
  c.opcode = static_cast<std::uint16_t>(Opcode::SlewTo);
  c.args = {0.5, -0.25, 1.0, 0.01, 0.001, 0.0};
  json cmd = ground::toJson(c);
  a.annotate(ground::TopicId::Command, cmd);  // seen on acs/command, as a recording has it
  json ok = ground::toJson(CommandResponse{1, 2, 5, c.opcode, CommandStatus::Ok, kNoArgument});
  a.annotate(ground::TopicId::CommandResponse, ok);
  const double degPerRad = 180.0 / std::acos(-1.0);
  DOUBLES_EQUAL(0.5 * degPerRad, ok["page"]["target_euler321_deg"]["roll"].get<double>(), 1e-12);
  DOUBLES_EQUAL(1.0 * degPerRad, ok["page"]["target_euler321_deg"]["yaw"].get<double>(), 1e-12);
  DOUBLES_EQUAL(-0.25 * degPerRad, ok["page"]["command"]["args"]["pitch_deg"].get<double>(), 1e-12);
  json refused = ground::toJson(CommandResponse{1, 2, 5, c.opcode, CommandStatus::Refused, 0});
  a.annotate(ground::TopicId::CommandResponse, refused);
  CHECK(!refused["page"].contains("target_euler321_deg"));
}

// ---- MCAP -----------------------------------------------------------------------------------

TEST_GROUP(GroundMcap){};

TEST(GroundMcap, WhatIsWrittenIsReadBack) {
  const fs::path path = scratch("roundtrip.mcap");
  {
    ground::McapWriter w(path, "test");
    CHECK_TEXT(w.ok(), w.error().c_str());
    const auto s = w.addSchema("T", R"({"type":"object"})");
    const auto a = w.addChannel(s, "acs/a");
    const auto b = w.addChannel(s, "acs/b");
    w.write(a, 100, 90, R"({"k":1})");
    w.write(b, 200, 0, R"({"k":2})");
    w.write(a, 300, 290, R"({"k":3})");
    CHECK(fs::exists(path.string() + ".partial"));
    CHECK(w.close());
  }
  CHECK(!fs::exists(path.string() + ".partial"));
  ground::McapReader r(path);
  CHECK_TEXT(r.ok(), r.error().c_str());
  const char* topics[] = {"acs/a", "acs/b", "acs/a"};
  const std::uint64_t times[] = {100, 200, 300};
  const std::uint32_t sequences[] = {0, 0, 1};
  for (int i = 0; i < 3; ++i) {
    const auto m = r.next();
    CHECK(m.has_value());
    STRCMP_EQUAL(topics[i], m->topic.c_str());
    STRCMP_EQUAL("json", m->encoding.c_str());
    UNSIGNED_LONGLONGS_EQUAL(times[i], m->log_time_ns);
    UNSIGNED_LONGS_EQUAL(sequences[i], m->sequence);
    STRCMP_EQUAL(("{\"k\":" + std::to_string(i + 1) + "}").c_str(), m->data.c_str());
    CHECK(!r.complete());
  }
  CHECK(!r.next().has_value());
  CHECK_TEXT(r.ok(), r.error().c_str());
  // The summary and footer were there, and agree with the data: three messages, two channels.
  CHECK(r.complete());
  fs::remove(path);
}

TEST(GroundMcap, ARecordingNeverReplacesAFile) {
  const fs::path path = scratch("kept.mcap");
  const fs::path partial = path.string() + ".partial";
  writeBytes(path, "a recording of yesterday");
  {
    ground::McapWriter w(path, "test");
    CHECK(!w.ok());
    CHECK(w.existed());
    CHECK_CONTAINS(w.error(), path.string() + " exists");
    CHECK(!w.close());
  }
  STRCMP_EQUAL("a recording of yesterday", readBytes(path).c_str());
  CHECK(!fs::exists(partial));
  fs::remove(path);
  writeBytes(partial, "a crashed bridge's");
  {
    ground::McapWriter w(path, "test");
    CHECK(w.existed());
    CHECK_CONTAINS(w.error(), partial.string() + " exists");
  }
  STRCMP_EQUAL("a crashed bridge's", readBytes(partial).c_str());
  CHECK(!fs::exists(path));
  fs::remove(partial);
  // Two bridges on one file: the second is refused while the first records. A file made
  // meanwhile under the final name is kept, and the recording stays whole in .partial.
  {
    ground::McapWriter first(path, "test");
    CHECK_TEXT(first.ok(), first.error().c_str());
    ground::McapWriter second(path, "test");
    CHECK(second.existed());
    CHECK_CONTAINS(second.error(), partial.string() + " exists");
    writeBytes(path, "made meanwhile");
    CHECK(!first.close());
    CHECK_CONTAINS(first.error(), "the recording stays in " + partial.string());
    CHECK(!first.existed());
  }
  STRCMP_EQUAL("made meanwhile", readBytes(path).c_str());
  ground::McapReader r(partial);
  LONGS_EQUAL(0, readAll(r));
  CHECK_TEXT(r.complete(), r.error().c_str());
  fs::remove(path);
  fs::remove(partial);
}

TEST(GroundMcap, AChangedByteIsFoundByItsCrcAndTheRecordNamed) {
  const fs::path path = scratch("crc.mcap");
  writeSample(path, 3);
  const std::string good = readBytes(path);
  const std::uint64_t summaryStart = le64At(good, good.size() - kFooterFromEnd + 9);
  const std::uint64_t dataEnd = summaryStart - (1 + 8 + 4);
  // A payload changed with its length kept: still JSON, only the data section's CRC sees it.
  std::string bad = good;
  bad[bad.find("{\"k\":2}") + 5] = '7';
  writeBytes(path, bad);
  {
    ground::McapReader r(path);
    LONGS_EQUAL(3, readAll(r));
    CHECK(!r.ok());
    CHECK_CONTAINS(r.error(), "the data end record at byte " + std::to_string(dataEnd));
    CHECK(!r.complete());
  }
  // The footer's summary CRC changed.
  bad = good;
  bad[bad.size() - 8 - 1] = static_cast<char>(bad[bad.size() - 8 - 1] ^ 0x01);
  writeBytes(path, bad);
  {
    ground::McapReader r(path);
    LONGS_EQUAL(3, readAll(r));
    CHECK_CONTAINS(r.error(), "the footer at byte " + std::to_string(good.size() - kFooterFromEnd) +
                                  " gives a summary CRC");
  }
  fs::remove(path);
}

TEST(GroundMcap, TheSummaryAndTheFooterAreReadAndChecked) {
  const fs::path path = scratch("summary.mcap");
  writeSample(path, 3);
  const std::string good = readBytes(path);
  const std::uint64_t summaryStart = le64At(good, good.size() - kFooterFromEnd + 9);
  const std::uint64_t offsetsStart = le64At(good, good.size() - kFooterFromEnd + 17);
  // Cut before the data end, as a crash leaves it: every message, no error, not complete.
  writeBytes(path, good.substr(0, summaryStart - 13));
  {
    ground::McapReader r(path);
    LONGS_EQUAL(3, readAll(r));
    CHECK_TEXT(r.ok(), r.error().c_str());
    CHECK(!r.complete());
  }
  // Cut after the data end: a summary was promised and is missing.
  writeBytes(path, good.substr(0, summaryStart));
  {
    ground::McapReader r(path);
    readAll(r);
    CHECK_CONTAINS(r.error(), "ends after its data end without a footer");
  }
  // The statistics, found through the summary offsets (opcode 0x0E: group opcode, start,
  // length), made to claim a fourth message.
  std::size_t statistics = 0;
  for (std::size_t at = offsetsStart; at + 26 <= good.size() - kFooterFromEnd; at += 26) {
    if (good[at + 9] == 0x0B) {
      statistics = le64At(good, at + 10);
    }
  }
  CHECK(statistics > summaryStart);
  std::string bad = good;
  bad[statistics + 9] = 4;
  writeBytes(path, bad);
  {
    ground::McapReader r(path);
    readAll(r);
    CHECK_CONTAINS(r.error(), "the statistics record at byte " + std::to_string(statistics) +
                                  " says 4 messages on 1 channels; the data section holds 3");
  }
  // Bytes after the closing magic.
  writeBytes(path, good + "x");
  {
    ground::McapReader r(path);
    readAll(r);
    CHECK_CONTAINS(r.error(), "not followed by the closing MCAP magic and the end of the file");
  }
  fs::remove(path);
}

TEST(GroundMcap, AChunkIsCheckedAgainstItsCrc) {
  const std::string records =
      mcapRecord(0x04, le<std::uint16_t>(1) + le<std::uint16_t>(0) + mcapString("acs/a") +
                           mcapString("json") + le<std::uint32_t>(0)) +
      mcapRecord(0x05, le<std::uint16_t>(1) + le<std::uint32_t>(0) + le<std::uint64_t>(5) +
                           le<std::uint64_t>(0) + "{}");
  boost::crc_32_type crc;
  crc.process_bytes(records.data(), records.size());
  const auto file = [&](std::uint32_t chunkCrc) {
    const std::string chunk = le<std::uint64_t>(5) + le<std::uint64_t>(5) +
                              le<std::uint64_t>(records.size()) + le<std::uint32_t>(chunkCrc) +
                              mcapString("") + le<std::uint64_t>(records.size()) + records;
    return kMagic + mcapRecord(0x01, mcapString("") + mcapString("x")) + mcapRecord(0x06, chunk) +
           mcapRecord(0x0F, le<std::uint32_t>(0)) +
           mcapRecord(0x02, le<std::uint64_t>(0) + le<std::uint64_t>(0) + le<std::uint32_t>(0)) +
           kMagic;
  };
  const fs::path path = scratch("chunk.mcap");
  writeBytes(path, file(crc.checksum()));
  {
    ground::McapReader r(path);
    LONGS_EQUAL(1, readAll(r));
    CHECK_TEXT(r.complete(), r.error().c_str());
  }
  writeBytes(path, file(crc.checksum() ^ 1U));
  {
    ground::McapReader r(path);
    LONGS_EQUAL(0, readAll(r));
    // The magic (8) and the header record (9 + 4 + 5) come first.
    CHECK_CONTAINS(r.error(), "the chunk record at byte 26 does not match its CRC");
  }
  fs::remove(path);
}

TEST(GroundMcap, AReplayRefusesAMessageItCannotServeAndNamesItsRecord) {
  const fs::path path = scratch("deep.mcap");
  const std::string deep =
      R"({"step":)" + std::string(100000, '[') + std::string(100000, ']') + "}";
  const struct {
    std::string data;
    const char* why;
  } cases[] = {{deep, "nested deeper than 64 levels"},
               {R"({"step":1,"step":2})", "key \"step\" given twice"},
               {"[1,2]", "not a JSON object"},
               {R"({"step":)", "not JSON"}};
  for (const auto& c : cases) {
    {
      ground::McapWriter w(path, "test");
      const auto ch = w.addChannel(w.addSchema("acs::AttitudeState", "{}"), "acs/state");
      w.write(ch, 1, 0, R"({"step":0})");
      w.write(ch, 2, 0, c.data);
      CHECK(w.close());
    }
    // The second message record follows the first's data; its own data comes after a 9-byte
    // prefix and 2 + 4 + 8 + 8 bytes of fields.
    const std::string bytes = readBytes(path);
    const std::size_t record = bytes.find(R"({"step":0})") + 10;
    CHECK(bytes.compare(record + 31, c.data.size(), c.data) == 0);
    std::uint64_t messages = 0;
    const std::string error = ground::Replay::check(path, &messages);
    CHECK_CONTAINS(error, path.string() + ": message 1 on acs/state (the record at byte " +
                              std::to_string(record) + "): ");
    CHECK_CONTAINS(error, c.why);
    fs::remove(path);
  }
}

TEST(GroundMcap, ACutFileEndsWhereItWasCutAndJunkIsRefused) {
  const fs::path path = scratch("cut.mcap");
  {
    ground::McapWriter w(path, "test");
    const auto c = w.addChannel(w.addSchema("T", "{}"), "acs/a");
    for (int i = 0; i < 10; ++i) {
      w.write(c, static_cast<std::uint64_t>(i), 0, R"({"k":0})");
    }
    w.close();
  }
  // Cut in the middle of the 6th message record: five messages, then a clear error.
  const std::uintmax_t size = fs::file_size(path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes(size, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  std::size_t sixth = 0;
  for (int i = 0; i < 6; ++i) {
    sixth = bytes.find("{\"k\":0}", sixth) + 1;
  }
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(sixth));
  ground::McapReader r(path);
  int n = 0;
  while (r.next()) {
    ++n;
  }
  LONGS_EQUAL(5, n);
  CHECK_CONTAINS(r.error(), "truncated record");
  std::ofstream(path, std::ios::binary) << "not an mcap file at all";
  ground::McapReader junk(path);
  CHECK(!junk.ok());
  CHECK_CONTAINS(junk.error(), "not an MCAP file");
  fs::remove(path);
}

// ---- Access: Host, Origin, token ------------------------------------------------------------

TEST_GROUP(GroundAccess){};

// Each is one of the allowed values with something put before, inside or after it: a check
// that compares prefixes, suffixes or parts would take some of them.
TEST(GroundAccess, HostIsTheListenAddressWithItsPortExactly) {
  const ground::Access a("127.0.0.1", 8080, {"http://ground.example:9000"}, "");
  for (const char* host : {"127.0.0.1:8080", "localhost:8080", "ground.example:9000"}) {
    CHECK_TEXT(a.hostAllowed(host), host);
  }
  for (const char* host :
       {"", "127.0.0.1", "127.0.0.1:808", "127.0.0.1:80800", "127.0.0.1:8080.evil.example",
        "127.0.0.1:8080/x", "127.0.0.1:8080@evil", "evil.127.0.0.1:8080", " 127.0.0.1:8080",
        "127.0.0.1:8080 ", "127.0.0.2:8080", "LOCALHOST:8080", "localhost", "ground.example",
        "ground.example:9000.evil.example", "ground.example:90001", "evil.example:8080"}) {
    CHECK_TEXT(!a.hostAllowed(host), host);
  }
}

TEST(GroundAccess, OriginIsThePagesOriginExactly) {
  const ground::Access a("127.0.0.1", 8080, {"http://ground.example:9000"}, "");
  for (const char* origin :
       {"http://127.0.0.1:8080", "http://localhost:8080", "http://ground.example:9000"}) {
    CHECK_TEXT(a.originAllowed(origin), origin);
  }
  for (const char* origin :
       {"", "null", "127.0.0.1:8080", "http://127.0.0.1", "http://127.0.0.1:8081",
        "https://127.0.0.1:8080", "http://127.0.0.1:8080.evil.example", "http://127.0.0.1:8080/x",
        "http://127.0.0.1:8080@evil", "http://127.0.0.1:8080@evil.example",
        "http://127.0.0.1:80800", "http://127.0.0.1:8080 ", "xhttp://127.0.0.1:8080",
        "http://localhost:8080.evil.example", "http://ground.example:9000.evil.example",
        "http://ground.example:9000/x", "http://evil.example"}) {
    CHECK_TEXT(!a.originAllowed(origin), origin);
  }
  STRCMP_EQUAL("http://127.0.0.1:8080", a.pageOrigin().c_str());
}

TEST(GroundAccess, PortEightyMayBeLeftOutAndOffLoopbackNoLocalhost) {
  const ground::Access a("198.18.7.2", 80, {}, "0123456789abcdef");
  for (const char* host : {"198.18.7.2:80", "198.18.7.2"}) {
    CHECK_TEXT(a.hostAllowed(host), host);
  }
  CHECK(a.originAllowed("http://198.18.7.2"));
  CHECK(!a.hostAllowed("localhost:80"));
  CHECK(!a.hostAllowed("localhost"));
  CHECK(!a.originAllowed("http://localhost"));
  CHECK(!a.originAllowed("http://198.18.7.2.evil.example"));
  // Off loopback the stream needs the token too; on loopback only commands do.
  CHECK(a.streamNeedsToken());
  CHECK(!ground::Access("127.0.0.1", 80, {}, "0123456789abcdef").streamNeedsToken());
  CHECK(!ground::Access("198.18.7.2", 80, {}, "").streamNeedsToken());
}

TEST(GroundAccess, OffLoopbackTheStreamTakesTheTokenAsItsSubprotocol) {
  const std::string token = "0123456789abcdef";
  std::string hex;
  for (const char c : token) {
    char two[3];
    std::snprintf(two, sizeof two, "%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
    hex += two;
  }
  const std::string offer = "acs-token." + hex;
  const ground::Access a("198.18.7.2", 8088, {}, token);
  for (const std::string& ok : {offer, "chat, " + offer, " " + offer + " ", offer + ",x"}) {
    CHECK_TEXT(a.streamAuthorized(ok), ok.c_str());
    STRCMP_EQUAL(offer.c_str(), a.streamProtocol(ok).c_str());
  }
  std::string upper = offer;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (const std::string& bad : {std::string(), "acs-token." + token, offer + "00",
                                 offer.substr(0, offer.size() - 1), upper, "x" + offer}) {
    CHECK_TEXT(!a.streamAuthorized(bad), bad.c_str());
    STRCMP_EQUAL("", a.streamProtocol(bad).c_str());
  }
  // On loopback the stream needs nothing, and nothing is answered unless the token is offered.
  const ground::Access local("127.0.0.1", 8088, {}, token);
  CHECK(local.streamAuthorized(""));
  STRCMP_EQUAL("", local.streamProtocol("").c_str());
  STRCMP_EQUAL(offer.c_str(), local.streamProtocol(offer).c_str());
}

TEST(GroundAccess, TheTokenIsTheWholeBearerValue) {
  const ground::Access a("127.0.0.1", 8080, {}, "0123456789abcdef");
  CHECK(a.tokenRequired());
  CHECK(a.authorized("Bearer 0123456789abcdef"));
  for (const char* auth :
       {"", "Bearer ", "Bearer 0123456789abcde", "Bearer 0123456789abcdefx",
        "bearer 0123456789abcdef", "Basic 0123456789abcdef", "Bearer  0123456789abcdef",
        "0123456789abcdef", "Bearer 1123456789abcdef"}) {
    CHECK_TEXT(!a.authorized(auth), auth);
  }
  CHECK(ground::Access("127.0.0.1", 8080, {}, "").authorized(""));
}

namespace http = boost::beast::http;

TEST(GroundAccess, EachRefusalHasItsStatusAndSaysWhatIsAllowed) {
  const ground::Access a("127.0.0.1", 8080, {}, "0123456789abcdef");
  CHECK(!a.requestRefusal("127.0.0.1:8080", "http://127.0.0.1:8080", true));
  CHECK(!a.requestRefusal("localhost:8080", "http://evil.example", false));  // a plain GET
  const auto host = a.requestRefusal("evil.example:8080", "http://127.0.0.1:8080", true);
  CHECK(host.has_value());
  CHECK(host->status == http::status::forbidden);
  CHECK_CONTAINS(host->reason, "Host \"evil.example:8080\" is not this bridge's address");
  CHECK_CONTAINS(host->reason, "open http://127.0.0.1:8080/");
  const auto origin = a.requestRefusal("127.0.0.1:8080", "http://evil.example", true);
  CHECK(origin.has_value());
  CHECK(origin->status == http::status::forbidden);
  CHECK_CONTAINS(origin->reason, "Origin \"http://evil.example\" is not this bridge's page");

  CHECK(!a.commandRefusal("Bearer 0123456789abcdef"));
  const auto command = a.commandRefusal("Bearer 0123456789abcdeF");
  CHECK(command.has_value());
  CHECK(command->status == http::status::unauthorized);
  CHECK_CONTAINS(command->reason, "Authorization: Bearer");
  CHECK(!ground::Access("127.0.0.1", 8080, {}, "").commandRefusal(""));

  CHECK(!a.streamRefusal(""));  // on loopback the stream needs no token
  const auto stream = ground::Access("198.18.7.2", 8080, {}, "tok").streamRefusal("chat");
  CHECK(stream.has_value());
  CHECK(stream->status == http::status::unauthorized);
  CHECK_CONTAINS(stream->reason, "acs-token.HEX");
}

// The history is the stream's past: it needs the token exactly where the stream does.
TEST(GroundAccess, TheHistoryNeedsTheTokenWhereTheStreamDoes) {
  const ground::Access away("198.18.7.2", 8080, {}, "tok");
  CHECK(!away.historyRefusal("Bearer tok"));
  for (const char* auth : {"", "Bearer to", "Bearer tokx", "tok"}) {
    const auto refused = away.historyRefusal(auth);
    CHECK_TEXT(refused.has_value(), auth);
    CHECK(refused->status == http::status::unauthorized);
    CHECK_CONTAINS(refused->reason, "Authorization: Bearer");
  }
  CHECK(!ground::Access("127.0.0.1", 8080, {}, "tok").historyRefusal(""));
  CHECK(!ground::Access("198.18.7.2", 8080, {}, "").historyRefusal(""));
}

// ---- Page files -----------------------------------------------------------------------------

TEST_GROUP(GroundPageFiles){};

TEST(GroundPageFiles, OnlyPlainNamesInsideTheFolderAreFiles) {
  const fs::path root = "/page";
  const std::pair<const char*, const char*> named[] = {
      {"/", "/page/index.html"},
      {"/lib/", "/page/lib/index.html"},
      {"/openmct/", "/page/openmct/index.html"},
      {"/openmct/?x=1", "/page/openmct/index.html"},
      {"/openmct/acs-openmct.js", "/page/openmct/acs-openmct.js"},
      {"/vendor/openmct/fonts/Symbols-16px.woff", "/page/vendor/openmct/fonts/Symbols-16px.woff"},
      {"/app.js?v=2", "/page/app.js"},
      {"/lib/uplot.min.css", "/page/lib/uplot.min.css"},
      {"/a_b-c.json", "/page/a_b-c.json"}};
  for (const auto& [target, path] : named) {
    const auto file = ground::pageFile(target, root);
    CHECK_TEXT(file.has_value(), target);
    STRCMP_EQUAL(path, file->string().c_str());
  }
  for (const char* target : {"",
                             "index.html",
                             "/../etc/passwd",
                             "/lib/../../x",
                             "/.env",
                             "/lib/.hidden",
                             "//etc/passwd",
                             "/lib//x.js",
                             "/a%2e.js",
                             "/a b.js",
                             "/a\\b.js",
                             "/caf\xc3\xa9.js",
                             "//",
                             "//etc/x.json",
                             "/openmct//etc/x.json",
                             "/openmct/../../etc/passwd",
                             "/openmct/../",
                             "/openmct/./",
                             "/openmct/.git/",
                             "/openmct/%2e%2e/x.js",
                             "/openmct//",
                             "/.openmct/"}) {
    CHECK_TEXT(!ground::pageFile(target, root).has_value(), target);
  }
}

TEST(GroundPageFiles, AFileIsServedOnlyWithTheTypeOfItsExtension) {
  const fs::path root = scratch("_page");
  fs::create_directories(root / "lib.js");  // a folder with a served extension
  writeBytes(root / "index.html", "<p>hi</p>");
  writeBytes(root / "app.js", "let x;");
  writeBytes(root / "notes.txt", "not served");
  fs::create_directories(root / "openmct" / "empty");
  writeBytes(root / "openmct" / "index.html", "<p>mct</p>");
  writeBytes(root / "symbols.woff", std::string("wOFF\0\x01", 6));
  const std::pair<const char*, const char*> served[] = {
      {"/", "text/html; charset=utf-8"},
      {"/app.js", "text/javascript; charset=utf-8"},
      {"/openmct/", "text/html; charset=utf-8"},
      {"/symbols.woff", "font/woff"}};
  for (const auto& [target, type] : served) {
    const auto file = ground::readPageFile(target, root);
    CHECK_TEXT(file.has_value(), target);
    STRCMP_EQUAL(type, file->type);
    // Only the Open MCT view may evaluate strings as code.
    const bool openmct = std::string(target) == "/openmct/";
    STRCMP_EQUAL(openmct ? ground::kOpenMctPolicy : ground::kPagePolicy, file->policy);
    CHECK(contains(file->policy, "'unsafe-eval'") == openmct);
    STRCMP_EQUAL(readBytes(ground::pageFile(target, root).value()).c_str(), file->body.c_str());
  }
  // A file outside the folder, named by its absolute path after the target's own '/'.
  const fs::path outside = scratch("_outside.json");
  writeBytes(outside, "{}");
  // A folder without an index, and a folder named without its closing '/', are no files.
  for (const std::string& target :
       {std::string("/notes.txt"), std::string("/missing.js"), std::string("/lib.js"),
        std::string("/openmct"), std::string("/openmct/empty/"), "/" + outside.string()}) {
    CHECK_TEXT(!ground::readPageFile(target, root).has_value(), target.c_str());
  }
  fs::remove_all(root);
  fs::remove(outside);
}

// ---- Command tracking -----------------------------------------------------------------------

TEST_GROUP(GroundCommandTracker) { ground::Dictionary d = flightDictionary(); };

// A response within the timeout is the answer (200); without one the answer is OUTCOME_UNKNOWN
// (504) and a response after it counts late; at the cap further commands are refused (503).
TEST(GroundCommandTracker, EachCommandIsAnsweredOnceAndALateResponseCountsLate) {
  IGNORE_ALL_LEAKS_IN_TEST();  // asio keeps freed handler memory for reuse on its thread
  boost::asio::io_context io;
  const auto wallMs = [] {
    return static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                          std::chrono::system_clock::now().time_since_epoch())
                                          .count());
  };
  const std::uint32_t before = wallMs();
  ground::CommandTracker t(io, d, 0.05, 2);
  const std::uint32_t after = wallMs();
  const std::uint32_t first = t.nextSeq();
  CHECK(first - before <= after - before);  // the wall clock's ms, modulo 2^32
  UNSIGNED_LONGS_EQUAL(first + 1, t.nextSeq());

  std::vector<std::pair<http::status, json>> answers;
  const auto record = [&answers](http::status s, const json& body) {
    answers.emplace_back(s, body);
  };
  const std::uint16_t noop = d.byName("NOOP")->opcode;
  CommandIn a;
  a.seq = first;
  a.opcode = noop;
  CommandIn b = a;
  b.seq = first + 1;
  CHECK(!t.refusal());
  t.await(a, record);
  t.await(b, record);
  const auto full = t.refusal();
  CHECK(full.has_value());
  CHECK(full->status == http::status::service_unavailable);
  STRCMP_EQUAL("2 commands await their answers; retry later", full->reason.c_str());

  t.onResponse(CommandResponse{1, 10, a.seq, noop, CommandStatus::Ok, kNoArgument});
  LONGS_EQUAL(1, answers.size());
  CHECK(answers[0].first == http::status::ok);
  UNSIGNED_LONGS_EQUAL(a.seq, answers[0].second["seq"].get<std::uint32_t>());
  STRCMP_EQUAL("OK", answers[0].second["status"].get<std::string>().c_str());
  CHECK(answers[0].second["round_trip_ms"].get<double>() >= 0.0);
  UNSIGNED_LONGS_EQUAL(1, t.pending());

  io.run();  // until b's timeout: nothing else is left to run
  LONGS_EQUAL(2, answers.size());
  CHECK(answers[1].first == http::status::gateway_timeout);
  UNSIGNED_LONGS_EQUAL(b.seq, answers[1].second["seq"].get<std::uint32_t>());
  STRCMP_EQUAL("OUTCOME_UNKNOWN", answers[1].second["status"].get<std::string>().c_str());
  CHECK_CONTAINS(answers[1].second["reason"].get<std::string>(), "no answer within 0.05 s");
  CHECK(answers[1].second["round_trip_ms"].get<double>() >= 50.0);
  UNSIGNED_LONGS_EQUAL(0, t.pending());
  UNSIGNED_LONGS_EQUAL(1, t.counts().unknown);

  t.onResponse(CommandResponse{1, 11, b.seq, noop, CommandStatus::Ok, kNoArgument});
  t.onResponse(CommandResponse{1, 12, b.seq + 100, noop, CommandStatus::Ok, kNoArgument});
  LONGS_EQUAL(2, answers.size());  // answered once each; a stranger's response is not ours
  UNSIGNED_LONGLONGS_EQUAL(1, t.counts().answered);
  UNSIGNED_LONGLONGS_EQUAL(1, t.counts().late);
  UNSIGNED_LONGLONGS_EQUAL(0, t.counts().unknown);
}

// ---- Feed -----------------------------------------------------------------------------------

TEST_GROUP(GroundFeed) { ground::Dictionary d = flightDictionary(); };

TEST(GroundFeed, HistoryKeepsTheWindowAndEveryEvent) {
  ground::FeedOptions o;
  o.history_s = 10.0;
  o.history_batch_messages = 7;
  ground::Feed feed(d, o, nullptr);
  const std::uint64_t s = 1000000000ULL;
  for (std::uint64_t k = 0; k < 30; ++k) {  // one state a second for 30 s, events at 0 and 29
    StateIn st;
    st.step = k;
    feed.accept(ground::TopicId::State, ground::toJson(st), k * s, 0);
    if (k == 0 || k == 29) {
      EventRecord e;
      e.step = k;
      feed.accept(ground::TopicId::Event, ground::toJson(e), k * s, 0);
    }
    feed.accept(ground::TopicId::Torque, ground::toJson(TorqueOut{}), k * s, 0);  // not streamed
    CHECK(feed.takeBatch() != nullptr);
  }
  CHECK(feed.takeBatch() == nullptr);  // nothing new
  std::vector<std::uint64_t> states;
  int events = 0;
  for (const ground::Batch& b : feed.history()) {
    const json batch = json::parse(*b);
    CHECK(batch["history"].get<bool>());
    CHECK(batch["messages"].size() <= 7);
    for (const json& m : batch["messages"]) {
      const std::string topic = m["topic"];
      CHECK(topic != "acs/torque");
      if (topic == "acs/state") {
        states.push_back(m["data"]["step"]);
      }
      events += topic == "acs/event" ? 1 : 0;
    }
  }
  // The window: the newest is 29 s, so steps 19 ... 29 (age <= 10 s), oldest first.
  LONGS_EQUAL(11, states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    UNSIGNED_LONGLONGS_EQUAL(19 + i, states[i]);
  }
  LONGS_EQUAL(2, events);  // the one at 0 s too, whatever its age
  UNSIGNED_LONGLONGS_EQUAL(30, feed.counts()[static_cast<std::size_t>(ground::TopicId::Torque)]);
}

TEST(GroundFeed, TheRecorderGetsEveryTopicUnannotated) {
  const fs::path path = scratch("feed.mcap");
  {
    ground::McapWriter w(path, "test");
    ground::Feed feed(d, ground::FeedOptions{}, &w);
    feed.accept(ground::TopicId::Torque, ground::toJson(TorqueOut{}), 5, 4);
    feed.accept(ground::TopicId::State, ground::toJson(StateIn{}), 6, 3);
    w.close();
  }
  ground::McapReader r(path);
  const auto torque = r.next();
  const auto state = r.next();
  CHECK(torque && state);
  STRCMP_EQUAL("acs/torque", torque->topic.c_str());
  UNSIGNED_LONGLONGS_EQUAL(4, torque->publish_time_ns);
  STRCMP_EQUAL("acs/state", state->topic.c_str());
  CHECK(!json::parse(state->data).contains("page"));
  fs::remove(path);
}

// ---- History query --------------------------------------------------------------------------

TEST_GROUP(GroundHistory) { ground::Dictionary d = flightDictionary(); };

TEST(GroundHistory, AQueryNamesAStreamedTopicAndAWindow) {
  std::string error;
  const auto all = ground::parseHistoryQuery("topic=acs%2Fevent", &error);
  CHECK_TEXT(all.has_value(), error.c_str());
  CHECK(all->topic == ground::TopicId::Event);
  CHECK(std::isinf(all->start_ms) && all->start_ms < 0);
  CHECK(std::isinf(all->end_ms) && all->end_ms > 0);
  UNSIGNED_LONGLONGS_EQUAL(ground::kMaxHistoryMessages, all->limit);
  const auto q = ground::parseHistoryQuery(
      "start=1.7e12&topic=acs/telemetry&end=1700000000500&limit=7", &error);
  CHECK_TEXT(q.has_value(), error.c_str());
  CHECK(q->topic == ground::TopicId::Telemetry);
  DOUBLES_EQUAL(1.7e12, q->start_ms, 0.0);
  DOUBLES_EQUAL(1700000000500.0, q->end_ms, 0.0);
  UNSIGNED_LONGLONGS_EQUAL(7, q->limit);
  CHECK(ground::parseHistoryQuery("topic=acs/state&start=5&end=5", &error).has_value());
}

TEST(GroundHistory, EachBadQuerySaysWhatIsAllowed) {
  const std::pair<const char*, const char*> bad[] = {
      {"", "no topic"},
      {"start=1", "no topic"},
      {"topic=acs/torque", "not a streamed topic: one of acs/state"},
      {"topic=acs/command", "not a streamed topic"},
      {"topic=acs/nothing", "not a streamed topic"},
      {"topic=acs/state&topic=acs/state", "the key topic is given twice"},
      {"topic=acs/state&x=1", "unknown key \"x\": the keys are topic, start, end and limit"},
      {"topic=acs/state&start", "is not key=value"},
      {"topic=acs/state&start=%2", "is not key=value with %XX escapes"},
      {"topic=acs/state&start=%zz", "is not key=value"},
      {"topic=acs/state&start=", "start \"\" is not a finite number"},
      {"topic=acs/state&start=nan", "is not a finite number"},
      {"topic=acs/state&start=inf", "is not a finite number"},
      {"topic=acs/state&end=1e999", "end \"1e999\" is not a finite number"},
      {"topic=acs/state&start=5x", "is not a finite number"},
      {"topic=acs/state&start=+5", "is not a finite number"},
      {"topic=acs/state&start=%205", "is not a finite number"},
      {"topic=acs/state&start=5%00", "is not a finite number"},
      {"topic=acs/state&start=6&end=5", "start is after end"},
      {"topic=acs/state&limit=0", "limit \"0\" is not a whole number in 1 … 10000"},
      {"topic=acs/state&limit=10001", "is not a whole number in 1 … 10000"},
      {"topic=acs/state&limit=1.5", "is not a whole number"},
      {"topic=acs/state&limit=-1", "is not a whole number"}};
  for (const auto& [query, says] : bad) {
    std::string error;
    CHECK_TEXT(!ground::parseHistoryQuery(query, &error).has_value(), query);
    CHECK_CONTAINS(error, says);
  }
}

// States and telemetry one a second for 30 s, events at 0 s and 29 s: a window answers the
// messages of its topic whose receipt times lie in it, the limit keeps the newest.
TEST(GroundHistory, TheFeedAnswersItsTopicInTheWindowNewestKept) {
  ground::FeedOptions o;
  o.history_s = 100.0;
  ground::Feed feed(d, o, nullptr);
  const std::uint64_t s = 1000000000ULL;
  for (std::uint64_t k = 0; k < 30; ++k) {
    StateIn st;
    st.step = k;
    feed.accept(ground::TopicId::State, ground::toJson(st), k * s, 0);
    Telemetry tm;
    tm.step = 1000 + k;
    feed.accept(ground::TopicId::Telemetry, ground::toJson(tm), k * s, 0);
    if (k == 0 || k == 29) {
      feed.accept(ground::TopicId::Event, ground::toJson(EventRecord{}), k * s, 0);
    }
    feed.takeBatch();
  }
  const auto steps = [](const ground::HistoryAnswer& a) {
    std::vector<std::uint64_t> out;
    for (const ground::Batch& m : a.messages) {
      out.push_back(json::parse(*m)["data"]["step"]);
    }
    return out;
  };
  ground::HistoryQuery q;
  q.topic = ground::TopicId::Telemetry;
  q.start_ms = 10e3;
  q.end_ms = 20e3;
  ground::HistoryAnswer a = feed.query(q);
  std::vector<std::uint64_t> expected;
  for (std::uint64_t k = 10; k <= 20; ++k) {
    expected.push_back(1000 + k);
  }
  CHECK(steps(a) == expected);
  CHECK(!a.truncated);
  DOUBLES_EQUAL(0.0, a.oldest_ms.value(), 0.0);
  DOUBLES_EQUAL(29e3, a.newest_ms.value(), 0.0);
  q.limit = 4;
  a = feed.query(q);
  CHECK(steps(a) == std::vector<std::uint64_t>(expected.end() - 4, expected.end()));
  CHECK(a.truncated);
  q.topic = ground::TopicId::State;
  q.limit = 1;
  CHECK(steps(feed.query(q)) == std::vector<std::uint64_t>{20});
  q.topic = ground::TopicId::Event;
  q.start_ms = 0.0;
  q.end_ms = 30e3;
  q.limit = ground::kMaxHistoryMessages;
  LONGS_EQUAL(2, feed.query(q).messages.size());
  q.topic = ground::TopicId::CommandResponse;  // none held
  a = feed.query(q);
  CHECK(a.messages.empty() && !a.oldest_ms && !a.newest_ms);
}

TEST(GroundHistory, TheAnswerIsJsonWithItsWindowAndMessages) {
  ground::HistoryQuery q;
  q.topic = ground::TopicId::Telemetry;
  q.end_ms = 2.5;
  q.limit = 3;
  ground::HistoryAnswer a;
  a.messages = {std::make_shared<const std::string>(R"({"t":1})"),
                std::make_shared<const std::string>(R"({"t":2})")};
  a.truncated = true;
  a.oldest_ms = 0.5;
  a.newest_ms = 2.0;
  const json j = json::parse(ground::historyText(q, a));
  STRCMP_EQUAL("acs/telemetry", j["topic"].get<std::string>().c_str());
  CHECK(j["start"].is_null());
  DOUBLES_EQUAL(2.5, j["end"].get<double>(), 0.0);
  LONGS_EQUAL(3, j["limit"].get<int>());
  CHECK(j["truncated"].get<bool>());
  DOUBLES_EQUAL(0.5, j["oldest"].get<double>(), 0.0);
  DOUBLES_EQUAL(2.0, j["newest"].get<double>(), 0.0);
  CHECK(j["messages"] == json::parse(R"([{"t":1},{"t":2}])"));
  CHECK(json::parse(ground::historyText(q, ground::HistoryAnswer{}))["oldest"].is_null());
}
