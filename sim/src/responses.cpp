#include "acs/sim/responses.hpp"

#include "acs/dictionary.hpp"
#include "acs/sim/summary.hpp"

namespace acs::sim {

namespace {

std::string opcodeName(std::uint16_t opcode) {
  return opcode < dictionary::kCommands.size() ? dictionary::kCommands[opcode].name
                                               : "opcode " + std::to_string(opcode);
}

std::string statusName(CommandStatus status) {
  const char* named = dictionary::nameOf("command_statuses", static_cast<std::uint32_t>(status));
  return named != nullptr ? named : "status " + std::to_string(static_cast<int>(status));
}

// The bad argument's name, or "" (none, or an opcode without that argument).
std::string argumentName(const CommandResponse& r) {
  if (r.argument == kNoArgument || r.opcode >= dictionary::kCommands.size()) {
    return {};
  }
  const dictionary::CommandInfo& c = dictionary::kCommands[r.opcode];
  return r.argument < c.arg_count ? c.args[r.argument].name : std::to_string(r.argument);
}

}  // namespace

void writeResponsesCsv(std::ostream& out, const std::vector<ResponseRow>& rows) {
  out << "run,error,step,seq,opcode,status,argument\n";
  for (const ResponseRow& row : rows) {
    const CommandResponse& r = row.response;
    out << row.run << ',' << name(row.error) << ',' << r.step << ',' << r.seq << ','
        << opcodeName(r.opcode) << ',' << statusName(r.status) << ',' << argumentName(r) << '\n';
  }
}

std::string responseLine(const ResponseRow& row) {
  const CommandResponse& r = row.response;
  std::string line = row.run + " " + name(row.error) + " step " + std::to_string(r.step) +
                     ": command " + std::to_string(r.seq) + " " + opcodeName(r.opcode) + " " +
                     statusName(r.status);
  if (const std::string argument = argumentName(r); !argument.empty()) {
    line += " (argument " + argument + ")";
  }
  return row.queue_full ? line + " (the command queue is full)" : line;
}

}  // namespace acs::sim
