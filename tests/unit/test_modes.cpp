// The mode transition table of fsw/README.md ("Mode transitions"), read from the README as
// written and run row by row on the component: every pair of mode and event is there once,
// the component ends each row in the mode the row says, and a command the row calls
// REFUSED is refused (the others accepted).
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "acs/component.hpp"
#include "acs/dictionary.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using namespace acs;

namespace {

struct Row {
  std::string from;
  std::string event;
  std::string to;
  std::string what;
};

std::string trimmed(const std::string& cell) {
  std::string s = cell;
  s.erase(0, s.find_first_not_of(" `"));
  s.erase(s.find_last_not_of(" `") + 1);
  return s;
}

//! The rows of the table under "### Mode transitions" in fsw/README.md.
std::vector<Row> readmeRows() {
  std::ifstream in(ACS_FSW_README);
  CHECK_TRUE(in.good());
  std::vector<Row> rows;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      inside = line == "### Mode transitions";
      continue;
    }
    if (!inside || line.rfind("| `", 0) != 0) {
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream cellStream(line.substr(1));
    std::string cell;
    while (std::getline(cellStream, cell, '|')) {
      cells.push_back(trimmed(cell));
    }
    CHECK_EQUAL(4U, cells.size());
    rows.push_back(Row{cells[0], cells[1], cells[2], cells[3]});
  }
  return rows;
}

const std::vector<std::string> kFroms{"STANDBY", "TRACK", "SAFE", "SAFE commanded"};
const std::vector<std::string> kEvents{
    "SET_MODE STANDBY", "SET_MODE TRACK", "SET_MODE SAFE", "SLEW_TO", "target", "5 bad", "3 good"};

//! The ideal component stepped one period at a time on the identity attitude at rest.
class Driver {
 public:
  Driver() { CHECK(fsw_.configure(ComponentConfig{}) == Status::Ok); }

  //! A step with a valid state; the response to `command` when one is given.
  CommandStatus valid(const TargetIn* target = nullptr, const CommandIn* command = nullptr) {
    StateIn s;
    s.run = 1;
    s.step = step_;
    s.t_s = static_cast<double>(step_) / 50.0;
    ++step_;
    const auto out = fsw_.step(&s, target, command, command != nullptr ? 1 : 0);
    return out.response_count > 0 ? out.responses[0].status : CommandStatus::Ok;
  }
  void missing() {
    fsw_.step(nullptr, nullptr);
    ++step_;
  }
  CommandStatus command(Opcode opcode, std::array<double, kCommandArgs> args) {
    CommandIn c;
    c.seq = ++seq_;
    c.opcode = static_cast<std::uint16_t>(opcode);
    c.args = args;
    return valid(nullptr, &c);
  }
  void target() {
    TargetIn t;
    t.seq = ++seq_;
    t.q_ND = Quat(std::cos(0.15), 0.0, 0.0, std::sin(0.15));
    valid(&t);
  }
  std::string mode() const {
    return dictionary::nameOf("modes", static_cast<std::uint32_t>(fsw_.mode()));
  }

 private:
  AttitudeControlComponent fsw_;
  std::uint64_t step_ = 0;
  std::uint32_t seq_ = 0;
};

void reach(Driver& d, const std::string& from) {
  d.valid();
  if (from == "STANDBY") {
    return;
  }
  d.target();
  if (from == "SAFE") {
    for (int i = 0; i < 5; ++i) {
      d.missing();
    }
  } else if (from == "SAFE commanded") {
    CHECK(d.command(Opcode::SetMode, {2.0}) == CommandStatus::Ok);
  }
}

//! Runs the event; the command's response, or Ok for an event that is no command.
CommandStatus runEvent(Driver& d, const std::string& event) {
  const std::map<std::string, double> modes{
      {"SET_MODE STANDBY", 0.0}, {"SET_MODE TRACK", 1.0}, {"SET_MODE SAFE", 2.0}};
  if (const auto m = modes.find(event); m != modes.end()) {
    return d.command(Opcode::SetMode, {m->second});
  }
  if (event == "SLEW_TO") {
    return d.command(Opcode::SlewTo, {0.1, 0.0, 0.0, 0.01, 0.001});
  }
  if (event == "target") {
    d.target();
  } else if (event == "5 bad") {
    for (int i = 0; i < 5; ++i) {
      d.missing();
    }
  } else if (event == "3 good") {
    for (int i = 0; i < 3; ++i) {
      d.valid();
    }
  } else {
    FAIL(("unknown event " + event).c_str());
  }
  return CommandStatus::Ok;
}

}  // namespace

TEST_GROUP(Modes){};

TEST(Modes, TheReadmeTableHasEveryModeAndEventOnce) {
  std::set<std::pair<std::string, std::string>> seen;
  for (const Row& r : readmeRows()) {
    CHECK_TRUE_TEXT(seen.insert({r.from, r.event}).second, (r.from + ", " + r.event).c_str());
  }
  std::set<std::pair<std::string, std::string>> all;
  for (const std::string& from : kFroms) {
    for (const std::string& event : kEvents) {
      all.insert({from, event});
    }
  }
  CHECK_TRUE(seen == all);
}

TEST(Modes, TheComponentDoesWhatEachRowSays) {
  const std::vector<Row> rows = readmeRows();
  CHECK_EQUAL(kFroms.size() * kEvents.size(), rows.size());
  for (const Row& r : rows) {
    Driver d;
    reach(d, r.from);
    const bool commanded = r.from == "SAFE commanded";
    STRCMP_EQUAL_TEXT(commanded ? "SAFE" : r.from.c_str(), d.mode().c_str(), r.from.c_str());
    const CommandStatus status = runEvent(d, r.event);
    const std::string row = r.from + ", " + r.event;
    STRCMP_EQUAL_TEXT(r.to.c_str(), d.mode().c_str(), row.c_str());
    const bool refused = r.what.rfind("REFUSED", 0) == 0;
    CHECK_TRUE_TEXT((status == CommandStatus::Refused) == refused, row.c_str());
    CHECK_TRUE_TEXT(refused || status == CommandStatus::Ok, row.c_str());
  }
}
