// The mode transition table of fsw/README.md ("Mode transitions"), read from the README as
// written: every pair of state and event is there once, each row says what the code's table
// (acs/modes.hpp) says, and the component does what each row says: it ends the row in the
// state the row names, a command refused "always" is refused, and a guarded command is
// accepted with its guards met and refused without a valid attitude (or, from STANDBY,
// without a target).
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
  std::string refused;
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
    CHECK_EQUAL(5U, cells.size());
    rows.push_back(Row{cells[0], cells[1], cells[2], cells[3], cells[4]});
  }
  return rows;
}

const std::vector<std::string> kFroms{"STANDBY", "TRACK", "SAFE", "SAFE commanded"};
const std::vector<std::string> kEvents{
    "SET_MODE STANDBY", "SET_MODE TRACK", "SET_MODE SAFE", "SLEW_TO", "target", "5 bad", "3 good"};

//! The index of `name` in `names`; fails the test when it is not there.
template <typename Names>
std::size_t indexOf(const Names& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (name == names[i]) {
      return i;
    }
  }
  FAIL(("no such name " + name).c_str());
  return 0;
}

//! A cell's text as the README prints an empty one.
std::string cellOf(const char* text) { return std::string(text).empty() ? "—" : text; }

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
    last_valid_ = step_++;
    const auto out = fsw_.step(&s, target, command, command != nullptr ? 1 : 0);
    return out.response_count > 0 ? out.responses[0].status : CommandStatus::Ok;
  }
  //! A target with a sample that is not newer than the last one: ignored, the target taken.
  void ignoredTarget() {
    StateIn s;
    s.run = 1;
    s.step = last_valid_;
    s.t_s = static_cast<double>(last_valid_) / 50.0;
    TargetIn t;
    t.seq = ++seq_;
    t.q_ND = Quat(std::cos(0.15), 0.0, 0.0, std::sin(0.15));
    fsw_.step(&s, &t);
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
  std::uint64_t last_valid_ = 0;
  std::uint32_t seq_ = 0;
};

//! Reaches `from` with a valid attitude now; a target in force unless `from` is STANDBY, or
//! there too with `target` (one taken on an ignored sample, so STANDBY stays).
void reach(Driver& d, const std::string& from, bool target) {
  d.valid();
  if (from == "STANDBY") {
    if (target) {
      d.ignoredTarget();
    }
    return;
  }
  d.target();
  if (from == "SAFE") {
    for (int i = 0; i < 5; ++i) {
      d.missing();
    }
    d.valid();  // a valid attitude now, 1 good: SAFE stays
  } else if (from == "SAFE commanded") {
    CHECK(d.command(Opcode::SetMode, {2.0}) == CommandStatus::Ok);
  }
}

//! The mode telemetry shows in a state of the table.
std::string modeOf(const std::string& state) { return state == "SAFE commanded" ? "SAFE" : state; }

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

TEST(Modes, EachReadmeRowIsTheCodesRule) {
  const std::vector<Row> rows = readmeRows();
  CHECK_EQUAL(kModeStates * kModeEvents, rows.size());
  for (const Row& r : rows) {
    const std::size_t from = indexOf(dictionary::kModeStateNames, r.from);
    const std::size_t event = indexOf(dictionary::kModeEventNames, r.event);
    const ModeRule rule = modeRule(static_cast<ModeState>(from), static_cast<ModeEvent>(event));
    const std::string row = r.from + ", " + r.event;
    STRCMP_EQUAL_TEXT(dictionary::kModeStateNames[static_cast<std::size_t>(rule.to)], r.to.c_str(),
                      row.c_str());
    const bool command = event <= static_cast<std::size_t>(ModeEvent::SlewTo);
    const std::string refused =
        command ? cellOf(dictionary::kModeGuardTexts[static_cast<std::size_t>(rule.refused)]) : "—";
    STRCMP_EQUAL_TEXT(refused.c_str(), r.refused.c_str(), row.c_str());
    STRCMP_EQUAL_TEXT(
        cellOf(dictionary::kModeActionMeanings[static_cast<std::size_t>(rule.action)]).c_str(),
        r.what.c_str(), row.c_str());
  }
}

TEST(Modes, TheComponentDoesWhatEachRowSays) {
  const std::vector<Row> rows = readmeRows();
  CHECK_EQUAL(kFroms.size() * kEvents.size(), rows.size());
  for (const Row& r : rows) {
    const std::string row = r.from + ", " + r.event;
    const bool needsTarget = r.refused.find("no target") != std::string::npos;
    Driver d;
    reach(d, r.from, needsTarget);
    STRCMP_EQUAL_TEXT(modeOf(r.from).c_str(), d.mode().c_str(), row.c_str());
    const CommandStatus status = runEvent(d, r.event);
    // The way out of SAFE: TRACK when a target is in force, as every row's but STANDBY's is.
    const bool resumes = r.what == "TRACK instead when a target is in force";
    const std::string expected = r.refused == "always" ? r.from : resumes ? "TRACK" : r.to;
    STRCMP_EQUAL_TEXT(modeOf(expected).c_str(), d.mode().c_str(), row.c_str());
    CHECK_TRUE_TEXT(status == (r.refused == "always" ? CommandStatus::Refused : CommandStatus::Ok),
                    row.c_str());
  }
}

TEST(Modes, AGuardedCommandIsRefusedWithoutWhatItNeeds) {
  std::size_t guarded = 0;
  for (const Row& r : readmeRows()) {
    if (r.refused.find("no valid attitude now") != 0) {
      continue;
    }
    ++guarded;
    const std::string row = r.from + ", " + r.event;
    Driver d;
    reach(d, r.from, false);
    d.missing();  // no valid attitude now
    const bool pending = r.from == "STANDBY" && r.refused.find("no target") != std::string::npos;
    if (pending) {
      d.ignoredTarget();  // the target alone is not enough
    }
    CHECK_TRUE_TEXT(runEvent(d, r.event) == CommandStatus::Refused, row.c_str());
    // The pending target's own event ("target") takes STANDBY to TRACK at the step's end.
    STRCMP_EQUAL_TEXT(pending ? "TRACK" : modeOf(r.from).c_str(), d.mode().c_str(), row.c_str());
    if (r.from == "STANDBY" && r.refused.find("no target") != std::string::npos) {
      Driver noTarget;
      reach(noTarget, r.from, false);
      CHECK_TRUE_TEXT(runEvent(noTarget, r.event) == CommandStatus::Refused, row.c_str());
      STRCMP_EQUAL_TEXT("STANDBY", noTarget.mode().c_str(), row.c_str());
    }
  }
  CHECK_EQUAL(4U + 4U + 2U, guarded);  // SET_MODE STANDBY, TRACK from each state; SLEW_TO from 2
}
