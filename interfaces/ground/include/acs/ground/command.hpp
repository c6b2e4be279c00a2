// The ground's command vocabulary: the dictionary (commands with their arguments, units and
// ranges, as acs-dictionary exports them) and the decoder of the console's JSON command
// posts (interfaces/ICD.md, "Ground console: commands"). No Fast DDS here: the libFuzzer
// target builds this unit alone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "acs/messages.hpp"

namespace acs::ground {

//! The largest POST /command body [bytes] and dictionary file [bytes] the bridge reads.
constexpr std::size_t kMaxCommandBody = 4096;
constexpr std::size_t kMaxDictionary = 1U << 20;
//! The deepest nesting of arrays and objects any JSON the bridge reads may have.
constexpr std::size_t kMaxJsonDepth = 64;

//! Parses JSON from a client or a file: nullopt and *error (one line: "not JSON: …" or "not
//! accepted JSON: …") for a syntax error, a number beyond the doubles, a key given twice in
//! one object, or nesting deeper than kMaxJsonDepth.
std::optional<nlohmann::json> readJson(std::string_view text, std::string* error);

struct ArgumentSpec {
  std::string name;
  std::string unit;  //!< SI, as the flight code takes it ("rad", "rad/s", "N·m", "" …)
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;

  //! "(0, 1e+12]", "[0, …)" or "any finite number".
  std::string rangeText() const;
};

struct CommandSpec {
  std::string name;
  std::uint16_t opcode = 0;
  std::vector<ArgumentSpec> args;  //!< in the order of CommandIn::args
};

struct EventSpec {
  std::uint16_t id = 0;
  std::string name;
};

class Dictionary {
 public:
  //! Parses and validates the dictionary's JSON text, acs-dictionary's shape (commands with
  //! "arguments", each with "name", "unit" and "range" {"min", "max" (null: none),
  //! "min_exclusive"}): nullopt and *error (one line) when it is not one. Keys other than
  //! those read here are kept for the page and otherwise ignored.
  static std::optional<Dictionary> parse(std::string_view text, std::string* error);

  const CommandSpec* byName(std::string_view name) const;
  const CommandSpec* byOpcode(std::uint16_t opcode) const;
  const EventSpec* event(std::uint16_t id) const;
  //! "NOOP, SET_MODE, …", for error messages.
  std::string commandNames() const;
  //! The JSON as given, served to the page.
  const std::string& text() const { return text_; }

 private:
  std::vector<CommandSpec> commands_;
  std::vector<EventSpec> events_;
  std::string text_;
};

//! A decoded POST /command body: the command (its seq left for the sender) or why not.
struct DecodedCommand {
  std::optional<CommandIn> command;
  std::string error;  //!< one line, for the HTTP 400 answer
};

//! Decodes {"opcode": NAME | 0-65535, "args": {name: value, …} | [v0, …]} (interfaces/ICD.md,
//! "Ground console: commands"). Named arguments are all required; a value is a number in the
//! dictionary's unit or {"value": x, "unit": u} with u the unit or its degree form (deg,
//! deg/s, deg/s²), converted here. A list gives up to six raw values in SI units and is the
//! only form for an opcode the dictionary does not know (the FSW then answers it).
DecodedCommand decodeCommand(std::string_view body, const Dictionary& dictionary);

//! "OK", "UNKNOWN_OPCODE", "BAD_ARGUMENT", "REFUSED", "DUPLICATE", else "STATUS_<n>".
std::string statusName(CommandStatus status);

//! The answer to a command, for the page and POST /command: seq, opcode, name, status, the
//! bad argument's name and a reason built from the dictionary. sent may be null (a response
//! to a command this bridge did not send).
nlohmann::json responseJson(const CommandResponse& response, const CommandIn* sent,
                            const Dictionary& dictionary);

//! The command's arguments by name, with angles also in degrees ("roll_deg"), for the page.
nlohmann::json commandJson(const CommandIn& command, const Dictionary& dictionary);

}  // namespace acs::ground
