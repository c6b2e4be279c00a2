#include "acs/sim/command_script.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "acs/dictionary.hpp"
#include "acs/sim/trial_csv.hpp"
#include "acs/units.hpp"

namespace acs::sim {

namespace {

namespace dict = acs::dictionary;

//! A time short of k·h by less than this fraction of a period is applied at step k, so that
//! decimal times of whole periods land on them (0.07 s at 100 Hz is 7.000000000000001 periods).
constexpr double kStepTolerance = 1e-6;
//! Step numbers stay exact in a double up to 2⁵³.
constexpr double kMaxPeriods = 9007199254740992.0;

//! The degree forms an SI unit may be written in.
struct DegreeForm {
  std::string_view si;
  std::string_view suffix;
};
constexpr DegreeForm kDegreeForms[] = {{"rad", "deg"}, {"rad/s", "deg/s"}, {"rad/s²", "deg/s2"}};

std::string inQuotes(std::string_view s) { return "'" + std::string(s) + "'"; }

//! The number at the start of `token` into `value`, the rest into `suffix`; the error of
//! from_chars when it starts with none or one out of a double's range.
std::errc leadingNumber(std::string_view token, double& value, std::string_view& suffix) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') {
    token.remove_prefix(1);  // from_chars takes no '+'
  }
  const char* end = token.data() + token.size();
  const std::from_chars_result r = std::from_chars(token.data(), end, value);
  suffix = std::string_view(r.ptr, static_cast<std::size_t>(end - r.ptr));
  return r.ec;
}

//! The value named `token` in `enumeration` into `value`; false when there is none.
bool namedValue(std::string_view enumeration, std::string_view token, double& value) {
  for (const dict::NamedValue& v : dict::kNamedValues) {
    if (enumeration == v.enumeration && token == v.name) {
      value = v.value;
      return true;
    }
  }
  return false;
}

std::string names(std::string_view enumeration) {
  std::string out;
  for (const dict::NamedValue& v : dict::kNamedValues) {
    if (enumeration == v.enumeration) {
      out += out.empty() ? "" : ", ";
      out += v.name;
    }
  }
  return out;
}

std::string howToWrite(std::string_view unit) {
  for (const DegreeForm& f : kDegreeForms) {
    if (unit == f.si) {
      return "a plain number in " + std::string(unit) + ", or one with " + std::string(f.suffix);
    }
  }
  return unit.empty() ? "a plain number" : "a plain number in " + std::string(unit);
}

//! One argument in SI into `value`; "" or what is wrong with it.
std::string argument(std::string_view token, const dict::ArgumentInfo& info, double& value) {
  const bool named = info.enumeration != nullptr;
  if (named && namedValue(info.enumeration, token, value)) {
    return "";
  }
  std::string_view suffix;
  const std::errc ec = leadingNumber(token, value, suffix);
  if (ec == std::errc::result_out_of_range) {
    return inQuotes(token) + " is out of the range of a double";
  }
  if (ec != std::errc()) {
    return inQuotes(token) + " is not a number" +
           (named ? " or one of " + names(info.enumeration) : "");
  }
  if (!std::isfinite(value)) {
    return inQuotes(token) + " is not a finite number";
  }
  if (suffix.empty()) {
    return "";
  }
  for (const DegreeForm& f : kDegreeForms) {
    if (suffix == f.suffix && f.si == info.unit) {
      value *= kRadPerDeg;
      return "";
    }
  }
  return "unit " + inQuotes(suffix) + " does not fit: write " + howToWrite(info.unit);
}

const dict::CommandInfo* commandNamed(std::string_view name) {
  for (const dict::CommandInfo& c : dict::kCommands) {
    if (name == c.name) {
      return &c;
    }
  }
  return nullptr;
}

std::string knownOpcodes() {
  std::string out;
  for (const dict::CommandInfo& c : dict::kCommands) {
    out += (out.empty() ? "" : ", ") + std::string(c.name);
  }
  return out;
}

std::string argumentCount(const dict::CommandInfo& c, std::size_t given) {
  std::string list;
  for (std::size_t i = 0; i < c.arg_count; ++i) {
    list += (i == 0 ? "" : " ") + std::string(c.args[i].name);
  }
  const std::string takes =
      c.arg_count == 0 ? "no arguments" : std::to_string(c.arg_count) + " arguments (" + list + ")";
  return std::string(c.name) + " takes " + takes + ", not " + std::to_string(given);
}

//! Reads lines one by one into commands, stopping at the first error.
class Parser {
 public:
  explicit Parser(const Timing& timing) : timing_(timing) {}

  //! "" or what is wrong with the line.
  std::string line(const std::string& text, int number, std::vector<ScriptedCommand>& out) {
    std::istringstream words(text.substr(0, text.find('#')));
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) {
      tokens.push_back(w);
    }
    if (tokens.empty()) {
      return "";
    }
    ScriptedCommand c;
    c.line = number;
    if (std::string e = time(tokens[0], c); !e.empty()) {
      return e;
    }
    if (tokens.size() < 2) {
      return "an opcode must follow the time (one of " + knownOpcodes() + ")";
    }
    const dict::CommandInfo* info = commandNamed(tokens[1]);
    if (info == nullptr) {
      return "unknown opcode " + inQuotes(tokens[1]) + " (known: " + knownOpcodes() + ")";
    }
    if (tokens.size() - 2 != info->arg_count) {
      return argumentCount(*info, tokens.size() - 2);
    }
    c.command.opcode = static_cast<std::uint16_t>(info->opcode);
    for (std::size_t i = 0; i < info->arg_count; ++i) {
      const std::string e = argument(tokens[i + 2], info->args[i], c.command.args[i]);
      if (!e.empty()) {
        return "argument " + std::to_string(i + 1) + " (" + info->args[i].name + "): " + e;
      }
    }
    c.command.seq = static_cast<std::uint32_t>(out.size() + 1);
    out.push_back(c);
    return "";
  }

 private:
  std::string time(const std::string& token, ScriptedCommand& c) {
    std::string_view suffix;
    if (leadingNumber(token, c.t_s, suffix) != std::errc() || !suffix.empty() ||
        !std::isfinite(c.t_s) || c.t_s < 0.0) {
      return "the time must be a number of seconds >= 0, not " + inQuotes(token);
    }
    if (!previous_.empty() && c.t_s < previous_t_s_) {
      return "time " + token + " s is before the previous command's " + previous_ + " s";
    }
    const double periods = c.t_s * timing_.rate_hz;
    if (periods > kMaxPeriods) {
      return "time " + token + " s is beyond the last step a run can have";
    }
    c.step = static_cast<std::uint64_t>(std::ceil(periods - kStepTolerance));
    if (c.step > timing_.lastStep()) {
      return "time " + token + " s is past the run's end (" + exact(timing_.duration_s) + " s at " +
             exact(timing_.rate_hz) + " Hz): the command would never be sent";
    }
    previous_ = token;
    previous_t_s_ = c.t_s;
    return "";
  }

  Timing timing_;
  std::string previous_;  //!< the previous command's time as written
  double previous_t_s_ = 0.0;
};

}  // namespace

CommandScript parseCommandScript(std::istream& in, const std::string& name, const Timing& timing) {
  CommandScript script;
  if (!(std::isfinite(timing.rate_hz) && timing.rate_hz > 0.0)) {
    script.error = name + ": the control rate must be a finite number of Hz above 0";
    return script;
  }
  Parser parser(timing);
  int number = 0;
  for (std::string text; std::getline(in, text);) {
    const std::string e = parser.line(text, ++number, script.commands);
    if (!e.empty()) {
      script.error = name;
      script.error += ":" + std::to_string(number) + ": " + e;
      script.commands.clear();
      return script;
    }
  }
  if (in.bad()) {
    script.error = "cannot read " + name + ": a read error";
    script.commands.clear();
  }
  return script;
}

CommandScript readCommandScript(const std::filesystem::path& path, const Timing& timing) {
  CommandScript script;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    script.error = "cannot read " + path.string() + ": it is a folder";
    return script;
  }
  errno = 0;
  std::ifstream in(path);
  if (!in) {
    script.error = "cannot read " + path.string() + ": " +
                   (errno != 0 ? std::strerror(errno) : "cannot open it");
    return script;
  }
  return parseCommandScript(in, path.string(), timing);
}

}  // namespace acs::sim
