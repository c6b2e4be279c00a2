// libFuzzer target of the console's JSON command decoder (interfaces/ground/src/command.cpp),
// built from that unit alone, without Fast DDS. The first byte picks what the rest is: even,
// a POST /command body against the small dictionary below (acs-dictionary's shape); odd, a
// dictionary, then a fixed body against it. Either gives a command or a one-line error, never a
// crash; a decoded command has only finite arguments; every answer text dumps as JSON.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "acs/ground/command.hpp"

using namespace acs;

namespace {

constexpr const char* kDictionary = R"({"commands": [
  {"name": "NOOP", "opcode": 0},
  {"name": "SET_MODE", "opcode": 1, "arguments": [{"name": "mode",
    "range": {"min": 0, "max": 2}, "enumeration": "modes"}]},
  {"name": "SLEW_TO", "opcode": 2, "arguments": [{"name": "roll", "unit": "rad"},
    {"name": "pitch", "unit": "rad"}, {"name": "yaw", "unit": "rad"},
    {"name": "rate", "unit": "rad/s", "range": {"min": 0, "max": null, "min_exclusive": true}},
    {"name": "accel", "unit": "rad/s^2"}]},
  {"name": "SET_GAINS", "opcode": 3, "arguments": [{"name": "k_q", "range": {"min": 0,
    "min_exclusive": true, "max": 1e12}}, {"name": "k_w", "range": {"min": 0,
    "min_exclusive": true, "max": 1e12}}]}],
  "events": [{"id": 7, "name": "MODE_CHANGE"}]})";
constexpr const char* kBody = R"({"opcode": "SLEW_TO", "args": [0.1, 0.2, 0.3]})";

void check(bool ok) {
  if (!ok) {
    std::abort();
  }
}

void decodeAndAnswer(std::string_view body, const ground::Dictionary& d, std::uint8_t status) {
  const ground::DecodedCommand r = ground::decodeCommand(body, d);
  check(r.command.has_value() != !r.error.empty());
  check(r.error.find('\n') == std::string::npos);
  if (!r.command) {
    return;
  }
  for (const double a : r.command->args) {
    check(std::isfinite(a));
  }
  const CommandResponse response{1,
                                 2,
                                 3,
                                 r.command->opcode,
                                 static_cast<CommandStatus>(status),
                                 static_cast<std::uint8_t>(status * 37U)};
  const auto replace = nlohmann::json::error_handler_t::replace;
  (void)ground::responseJson(response, &*r.command, d).dump(-1, ' ', false, replace);
  (void)ground::commandJson(*r.command, d).dump(-1, ' ', false, replace);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ground::Dictionary dictionary = [] {
    std::string error;
    auto d = ground::Dictionary::parse(kDictionary, &error);
    check(d.has_value());
    return *d;
  }();
  if (size == 0) {
    return 0;
  }
  const std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  if ((data[0] & 1U) == 0) {
    decodeAndAnswer(rest, dictionary, data[0] >> 1);
    return 0;
  }
  std::string error;
  const std::optional<ground::Dictionary> d = ground::Dictionary::parse(rest, &error);
  check(d.has_value() != !error.empty());
  if (d) {
    decodeAndAnswer(kBody, *d, data[0] >> 1);
  }
  return 0;
}
