// The command script of --commands: a full script with comments, units and mode names; the
// step of each time at two control rates; and each kind of bad line, named by its number.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "acs/sim/command_script.hpp"

#include <CppUTest/TestHarness.h>

using acs::Opcode;
using acs::sim::CommandScript;
using acs::sim::parseCommandScript;
using acs::sim::readCommandScript;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

//! A run long enough for every time the tests write.
constexpr double kLongRun_s = 1e6;

CommandScript parse(const std::string& text, double rate_hz = 50.0,
                    double duration_s = kLongRun_s) {
  std::istringstream in(text);
  return parseCommandScript(in, "cmds.txt", acs::sim::Timing{rate_hz, duration_s});
}

//! The script is refused with this message, which names the file and line.
void checkError(const std::string& text, const std::string& expected, double rate_hz = 50.0) {
  const CommandScript s = parse(text, rate_hz);
  STRCMP_EQUAL(expected.c_str(), s.error.c_str());
  CHECK(s.commands.empty());
}

std::uint16_t op(Opcode o) { return static_cast<std::uint16_t>(o); }

}  // namespace

TEST_GROUP(CommandScript){};

TEST(CommandScript, AScriptWithCommentsUnitsAndNames) {
  const CommandScript s = parse(
      "# a test script\n"
      "\n"
      "0      SET_GAINS 5e4 1e5     # scalar gains\n"
      "0      SET_TORQUE_LIMIT 0 0 0\n"
      "  1.5\tSLEW_TO 10deg -5deg +30deg 0.5deg/s 0.05deg/s2\r\n"
      "2      SLEW_TO 0.1 -0.2 0.3 0.01 0.001\n"
      "60     SET_MODE STANDBY\n"
      "61     SET_MODE 2\n"
      "62     NOOP\n"
      "   # the end\n"
      "62     CLEAR_COUNTERS");
  STRCMP_EQUAL("", s.error.c_str());
  UNSIGNED_LONGS_EQUAL(8, s.commands.size());
  const std::uint16_t opcodes[] = {op(Opcode::SetGains), op(Opcode::SetTorqueLimit),
                                   op(Opcode::SlewTo),   op(Opcode::SlewTo),
                                   op(Opcode::SetMode),  op(Opcode::SetMode),
                                   op(Opcode::Noop),     op(Opcode::ClearCounters)};
  const int lines[] = {3, 4, 5, 6, 7, 8, 9, 11};
  const std::uint64_t steps[] = {0, 0, 75, 100, 3000, 3050, 3100, 3100};
  for (std::size_t i = 0; i < s.commands.size(); ++i) {
    UNSIGNED_LONGS_EQUAL(opcodes[i], s.commands[i].command.opcode);
    UNSIGNED_LONGS_EQUAL(i + 1, s.commands[i].command.seq);  // numbered in file order
    LONGS_EQUAL(lines[i], s.commands[i].line);
    UNSIGNED_LONGS_EQUAL(steps[i], s.commands[i].step);
  }
  const auto& gains = s.commands[0].command.args;
  DOUBLES_EQUAL(5e4, gains[0], 0.0);
  DOUBLES_EQUAL(1e5, gains[1], 0.0);
  DOUBLES_EQUAL(0.0, gains[2], 0.0);  // unused arguments are zero
  // Degrees, once multiplied by π/180: the same rounding as here.
  const auto& slew = s.commands[2].command.args;
  DOUBLES_EQUAL(10.0 * kDeg, slew[0], 0.0);
  DOUBLES_EQUAL(-5.0 * kDeg, slew[1], 0.0);
  DOUBLES_EQUAL(30.0 * kDeg, slew[2], 0.0);
  DOUBLES_EQUAL(0.5 * kDeg, slew[3], 0.0);
  DOUBLES_EQUAL(0.05 * kDeg, slew[4], 0.0);
  DOUBLES_EQUAL(1.5, s.commands[2].t_s, 0.0);
  // Plain numbers are SI, kept exactly.
  const auto& si = s.commands[3].command.args;
  DOUBLES_EQUAL(0.1, si[0], 0.0);
  DOUBLES_EQUAL(0.001, si[4], 0.0);
  DOUBLES_EQUAL(0.0, s.commands[4].command.args[0], 0.0);  // STANDBY
  DOUBLES_EQUAL(2.0, s.commands[5].command.args[0], 0.0);
}

TEST(CommandScript, ATimeIsAppliedAtTheFirstStepAtOrAfterIt) {
  const CommandScript s = parse("0.3 NOOP\n0.31 NOOP\n0.4 NOOP\n1 NOOP\n", 10.0);
  const std::uint64_t steps[] = {3, 4, 4, 10};  // k = ceil(t·10)
  UNSIGNED_LONGS_EQUAL(4, s.commands.size());
  for (std::size_t i = 0; i < 4; ++i) {
    UNSIGNED_LONGS_EQUAL(steps[i], s.commands[i].step);
  }
  // 0.07 s × 100 Hz is 7.000000000000001 in doubles: still step 7, not 8.
  CHECK(0.07 * 100.0 > 7.0);
  UNSIGNED_LONGS_EQUAL(7, parse("0.07 NOOP", 100.0).commands.at(0).step);
  // Just past a step (by more than the 1e-6-period tolerance) is the next one.
  UNSIGNED_LONGS_EQUAL(8, parse("0.0700001 NOOP", 100.0).commands.at(0).step);
}

TEST(CommandScript, EqualTimesKeepFileOrderInOneStep) {
  const CommandScript s = parse("5 SET_MODE SAFE\n5 SET_MODE TRACK\n");
  UNSIGNED_LONGS_EQUAL(2, s.commands.size());
  UNSIGNED_LONGS_EQUAL(250, s.commands[0].step);
  UNSIGNED_LONGS_EQUAL(250, s.commands[1].step);
  DOUBLES_EQUAL(2.0, s.commands[0].command.args[0], 0.0);
  DOUBLES_EQUAL(1.0, s.commands[1].command.args[0], 0.0);
}

TEST(CommandScript, OutOfRangeValuesPassForTheFlightSoftwareToAnswer) {
  const CommandScript s = parse("0 SET_MODE 7\n0 SLEW_TO 400deg 0 0 -1 0\n");
  STRCMP_EQUAL("", s.error.c_str());
  DOUBLES_EQUAL(7.0, s.commands[0].command.args[0], 0.0);
  DOUBLES_EQUAL(400.0 * kDeg, s.commands[1].command.args[0], 0.0);
}

TEST(CommandScript, AnEmptyScriptHasNoCommands) {
  const CommandScript s = parse("# nothing\n\n   \n");
  STRCMP_EQUAL("", s.error.c_str());
  CHECK(s.commands.empty());
}

TEST(CommandScript, BadOpcodesAndArgumentCounts) {
  const std::string known =
      "NOOP, SET_MODE, SLEW_TO, SET_GAINS, SET_TORQUE_LIMIT, CLEAR_COUNTERS, "
      "SET_JET_ENABLE";
  checkError("0 NOOP\n1 SLEWTO 1 2 3 4 5\n",
             "cmds.txt:2: unknown opcode 'SLEWTO' (known: " + known + ")");
  checkError("0 noop\n", "cmds.txt:1: unknown opcode 'noop' (known: " + known + ")");
  checkError("\n3\n", "cmds.txt:2: an opcode must follow the time (one of " + known + ")");
  checkError("0 SLEW_TO 1 2 3\n",
             "cmds.txt:1: SLEW_TO takes 5 arguments (roll pitch yaw rate accel), not 3");
  checkError("0 NOOP 1\n", "cmds.txt:1: NOOP takes no arguments, not 1");
  checkError("0 SET_MODE\n", "cmds.txt:1: SET_MODE takes 1 arguments (mode), not 0");
}

TEST(CommandScript, BadArguments) {
  checkError("0 SET_GAINS 5e4 abc\n", "cmds.txt:1: argument 2 (k_w): 'abc' is not a number");
  checkError("0 SET_GAINS nan 1\n", "cmds.txt:1: argument 1 (k_q): 'nan' is not a finite number");
  checkError("0 SET_GAINS 1 -inf\n", "cmds.txt:1: argument 2 (k_w): '-inf' is not a finite number");
  checkError("0 SET_GAINS 1e999 1\n",
             "cmds.txt:1: argument 1 (k_q): '1e999' is out of the range of a double");
  checkError("0 SET_MODE TRAK\n",
             "cmds.txt:1: argument 1 (mode): 'TRAK' is not a number or one of STANDBY, TRACK, "
             "SAFE");
  checkError("0 SLEW_TO 1 2 3 4deg 5\n",
             "cmds.txt:1: argument 4 (rate): unit 'deg' does not fit: write a plain number in "
             "rad/s, or one with deg/s");
  checkError("0 SLEW_TO 1deg/s 2 3 4 5\n",
             "cmds.txt:1: argument 1 (roll): unit 'deg/s' does not fit: write a plain number in "
             "rad, or one with deg");
  checkError("0 SET_TORQUE_LIMIT 1 2deg 3\n",
             "cmds.txt:1: argument 2 (y): unit 'deg' does not fit: write a plain number in N·m");
  checkError("0 SET_MODE 1deg\n",
             "cmds.txt:1: argument 1 (mode): unit 'deg' does not fit: write a plain number");
  checkError("0 SET_GAINS 1 ++2\n", "cmds.txt:1: argument 2 (k_w): '++2' is not a number");
}

TEST(CommandScript, BadTimes) {
  checkError("1 NOOP\n0.5 NOOP\n", "cmds.txt:2: time 0.5 s is before the previous command's 1 s");
  checkError("-1 NOOP\n", "cmds.txt:1: the time must be a number of seconds >= 0, not '-1'");
  checkError("1s NOOP\n", "cmds.txt:1: the time must be a number of seconds >= 0, not '1s'");
  checkError("nan NOOP\n", "cmds.txt:1: the time must be a number of seconds >= 0, not 'nan'");
  checkError("inf NOOP\n", "cmds.txt:1: the time must be a number of seconds >= 0, not 'inf'");
  checkError("NOOP\n", "cmds.txt:1: the time must be a number of seconds >= 0, not 'NOOP'");
  checkError("1e300 NOOP\n", "cmds.txt:1: time 1e300 s is beyond the last step a run can have");
}

TEST(CommandScript, TimesPastTheRunAreRefused) {
  // 20 s at 50 Hz: steps 0 … 1000; 20 s is the last step, 20.01 s would be step 1001.
  CHECK(parse("0 NOOP\n20 NOOP\n", 50.0, 20.0).error.empty());
  LONGS_EQUAL(1000, parse("20 NOOP\n", 50.0, 20.0).commands.at(0).step);
  const CommandScript late = parse("0 NOOP\n# late\n20.01 NOOP\n", 50.0, 20.0);
  STRCMP_EQUAL(
      "cmds.txt:3: time 20.01 s is past the run's end (20 s at 50 Hz): the command would never "
      "be sent",
      late.error.c_str());
  CHECK(late.commands.empty());
  STRCMP_CONTAINS("cmds.txt:1: time 1e6 s is past the run's end",
                  parse("1e6 SET_MODE SAFE\n", 50.0, 20.0).error.c_str());
}

TEST(CommandScript, BadControlRates) {
  for (double rate : {0.0, -10.0, std::nan(""), HUGE_VAL}) {
    checkError("0 NOOP\n", "cmds.txt: the control rate must be a finite number of Hz above 0",
               rate);
  }
}

TEST(CommandScript, FilesAreReadOrTheReasonIsGiven) {
  const std::string path = "command_script_test.txt";
  {
    std::ofstream f(path);
    f << "0 NOOP\n2 SET_MODE SAFE\n";
  }
  const CommandScript s = readCommandScript(path, acs::sim::Timing{10.0, kLongRun_s});
  std::remove(path.c_str());
  STRCMP_EQUAL("", s.error.c_str());
  UNSIGNED_LONGS_EQUAL(2, s.commands.size());
  UNSIGNED_LONGS_EQUAL(20, s.commands[1].step);
  STRCMP_EQUAL(
      "cannot read no/such/file.txt: No such file or directory",
      readCommandScript("no/such/file.txt", acs::sim::Timing{10.0, kLongRun_s}).error.c_str());
  STRCMP_EQUAL("cannot read .: it is a folder",
               readCommandScript(".", acs::sim::Timing{10.0, kLongRun_s}).error.c_str());
  // Errors in a file name it.
  {
    std::ofstream f(path);
    f << "0 NOOP\nx NOOP\n";
  }
  const CommandScript bad = readCommandScript(path, acs::sim::Timing{10.0, kLongRun_s});
  std::remove(path.c_str());
  STRCMP_EQUAL("command_script_test.txt:2: the time must be a number of seconds >= 0, not 'x'",
               bad.error.c_str());
}
