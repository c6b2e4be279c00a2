// The event log: stamping and order, the ring's wrap and its lost count, the per-step bound,
// the throttling of rejection streaks, and the helpers that raise command, gimbal and mode
// events.
#include <cstdint>
#include <vector>

#include "acs/events.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::DrainResult;
using acs::EventBatch;
using acs::EventId;
using acs::EventLimits;
using acs::EventLog;
using acs::EventRecord;
using acs::Mode;
using acs::ModeCause;
using acs::Severity;
using acs::Streak;
namespace fault = acs::fault;

namespace {

constexpr std::size_t kRing = 64;  // the documented sizes
constexpr std::size_t kPerStep = 16;
constexpr std::uint32_t kEvery = 50;

struct Drained {
  std::vector<EventRecord> records;
  DrainResult result;
};

Drained drain(EventLog& log) {
  static EventBatch batch;  // 3.6 kB: not on the test's stack
  Drained d;
  d.result = log.drain(batch);
  d.records.assign(batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(d.result.count));
  return d;
}

void checkEvent(EventId id, double v0, double v1, double v2, double v3, const EventRecord& e) {
  UNSIGNED_LONGS_EQUAL(static_cast<std::uint16_t>(id), e.id);
  DOUBLES_EQUAL(v0, e.values[0], 0.0);
  DOUBLES_EQUAL(v1, e.values[1], 0.0);
  DOUBLES_EQUAL(v2, e.values[2], 0.0);
  DOUBLES_EQUAL(v3, e.values[3], 0.0);
}

//! Raises n ModeChanged events numbered by value 3, at most kPerStep per step.
void raiseNumbered(EventLog& log, std::size_t n, std::uint64_t& step) {
  for (std::size_t i = 0; i < n; ++i) {
    if (i % kPerStep == 0) {
      log.beginStep(1, step++);
    }
    CHECK(log.raise(EventId::ModeChanged, {0.0, 0.0, 0.0, static_cast<double>(i)}));
  }
}

}  // namespace

TEST_GROUP(Events){};

TEST(Events, TheDocumentedSizesAreTheCodesSizes) {
  UNSIGNED_LONGS_EQUAL(kRing, EventLimits::kRingSize);
  UNSIGNED_LONGS_EQUAL(kPerStep, EventLimits::kPerStep);
  UNSIGNED_LONGS_EQUAL(kEvery, EventLimits::kThrottleEvery);
}

TEST(Events, RecordsAreStampedAndDrainedOldestFirst) {
  EventLog log;
  log.beginStep(4, 10);
  log.raise(EventId::SafeEntered, {0.0, 5.0, 1.0, 0.0});
  log.beginStep(4, 11);
  log.raise(EventId::ImuLost, {0.5, 10.0, 0.0, 0.0});
  log.raise(EventId::GimbalWarningOff, {0.1, 0.0, 0.0, 0.0});
  UNSIGNED_LONGS_EQUAL(3, log.pending());
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(3, d.result.count);
  UNSIGNED_LONGS_EQUAL(0, d.result.overwritten);
  UNSIGNED_LONGS_EQUAL(0, d.result.dropped);
  checkEvent(EventId::SafeEntered, 0.0, 5.0, 1.0, 0.0, d.records[0]);
  checkEvent(EventId::ImuLost, 0.5, 10.0, 0.0, 0.0, d.records[1]);
  checkEvent(EventId::GimbalWarningOff, 0.1, 0.0, 0.0, 0.0, d.records[2]);
  UNSIGNED_LONGS_EQUAL(4, d.records[0].run);
  UNSIGNED_LONGS_EQUAL(10, d.records[0].step);
  UNSIGNED_LONGS_EQUAL(11, d.records[2].step);
  // Severities are the dictionary's (fsw/README.md, "Events").
  ENUMS_EQUAL_INT(Severity::WarningHi, d.records[0].severity);
  ENUMS_EQUAL_INT(Severity::WarningHi, d.records[1].severity);
  ENUMS_EQUAL_INT(Severity::ActivityLo, d.records[2].severity);
  // A drain empties the log.
  UNSIGNED_LONGS_EQUAL(0, log.pending());
  UNSIGNED_LONGS_EQUAL(0, drain(log).result.count);
}

TEST(Events, AFullRingKeepsTheNewestAndCountsTheOverwritten) {
  EventLog log;
  std::uint64_t step = 0;
  raiseNumbered(log, kRing + 5, step);
  UNSIGNED_LONGS_EQUAL(kRing, log.pending());
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(kRing + 1, d.result.count);
  UNSIGNED_LONGS_EQUAL(5, d.result.overwritten);
  UNSIGNED_LONGS_EQUAL(0, d.result.dropped);
  for (std::size_t i = 0; i < kRing; ++i) {
    DOUBLES_EQUAL(static_cast<double>(i + 5), d.records[i].values[3], 0.0);  // 0 … 4 lost
  }
  // The notice comes last, stamped with the current step, so steps never go backwards.
  const EventRecord& notice = d.records[kRing];
  checkEvent(EventId::EventsLost, 5.0, 0.0, 0.0, 0.0, notice);
  ENUMS_EQUAL_INT(Severity::WarningLo, notice.severity);
  UNSIGNED_LONGS_EQUAL(step - 1, notice.step);
  UNSIGNED_LONGS_EQUAL(d.records[kRing - 1].step, notice.step);
  // Reported once: the next drain starts clean.
  log.beginStep(1, step);
  log.raise(EventId::ImuLost, {});
  const Drained again = drain(log);
  UNSIGNED_LONGS_EQUAL(1, again.result.count);
  UNSIGNED_LONGS_EQUAL(0, again.result.overwritten);
}

TEST(Events, DrainingKeepsPaceWithARingThatWrappedBefore) {
  EventLog log;
  std::uint64_t step = 0;
  raiseNumbered(log, kRing / 2, step);
  drain(log);
  raiseNumbered(log, kRing, step);  // exactly full again, from a head that moved
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(kRing, d.result.count);
  for (std::size_t i = 0; i < kRing; ++i) {
    DOUBLES_EQUAL(static_cast<double>(i), d.records[i].values[3], 0.0);
  }
}

TEST(Events, AStepRaisesAtMostItsBoundAndTheRestIsCounted) {
  EventLog log;
  log.beginStep(2, 7);
  for (std::size_t i = 0; i < kPerStep + 3; ++i) {
    const bool kept = log.raise(EventId::CommandAccepted, {static_cast<double>(i), 0, 0, 0});
    CHECK(kept == (i < kPerStep));
  }
  log.beginStep(2, 8);  // a new budget
  CHECK(log.raise(EventId::CommandAccepted, {99.0, 0, 0, 0}));
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(kPerStep + 2, d.result.count);
  UNSIGNED_LONGS_EQUAL(3, d.result.dropped);
  DOUBLES_EQUAL(kPerStep - 1, d.records[kPerStep - 1].values[0], 0.0);
  DOUBLES_EQUAL(99.0, d.records[kPerStep].values[0], 0.0);
  checkEvent(EventId::EventsLost, 0.0, 3.0, 0.0, 0.0, d.records[kPerStep + 1]);
}

TEST(Events, AStreakRaisesItsFirstEveryFiftiethAndItsEnd) {
  EventLog log;
  std::vector<EventRecord> raised;
  const std::uint32_t n = 2 * kEvery + 20;
  for (std::uint32_t k = 1; k <= n; ++k) {
    log.beginStep(1, k);
    log.rejected(Streak::State, 1.0, static_cast<double>(k));  // reason, the input's step
    const Drained d = drain(log);
    raised.insert(raised.end(), d.records.begin(), d.records.end());
  }
  log.beginStep(1, n + 1);
  log.accepted(Streak::State);
  const Drained end = drain(log);
  // The first, the 50th and the 100th, each with the count so far, then the end with all.
  UNSIGNED_LONGS_EQUAL(3, raised.size());
  checkEvent(EventId::StateRejected, 1.0, 0.0, 1.0, 1.0, raised[0]);
  checkEvent(EventId::StateRejected, kEvery, 0.0, 1.0, kEvery, raised[1]);
  checkEvent(EventId::StateRejected, 2.0 * kEvery, 0.0, 1.0, 2.0 * kEvery, raised[2]);
  UNSIGNED_LONGS_EQUAL(kEvery, raised[1].step);
  UNSIGNED_LONGS_EQUAL(1, end.records.size());
  checkEvent(EventId::StateRejected, n, 1.0, 1.0, n, end.records[0]);
}

TEST(Events, AStreakWithNothingUnreportedEndsSilently) {
  EventLog log;
  log.beginStep(1, 1);
  log.rejected(Streak::Target, 0.0, 12.0);  // one rejection: raised at once
  log.accepted(Streak::Target);
  UNSIGNED_LONGS_EQUAL(1, log.pending());
  for (std::uint32_t k = 0; k < kEvery; ++k) {  // raised at 1 and at 50: nothing left over
    log.beginStep(1, 2 + k);
    log.rejected(Streak::Target, 2.0, 13.0);
  }
  log.accepted(Streak::Target);
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(3, d.result.count);
  checkEvent(EventId::TargetRejected, 1.0, 0.0, 0.0, 12.0, d.records[0]);
  checkEvent(EventId::TargetRejected, 1.0, 0.0, 2.0, 13.0, d.records[1]);
  checkEvent(EventId::TargetRejected, kEvery, 0.0, 2.0, 13.0, d.records[2]);
  log.accepted(Streak::Target);  // no streak at all
  UNSIGNED_LONGS_EQUAL(0, log.pending());
}

TEST(Events, TwoStreaksAreCountedApart) {
  EventLog log;
  log.beginStep(1, 1);
  log.rejected(Streak::State, 0.0, 1.0);
  log.rejected(Streak::State, 0.0, 1.0);
  log.rejected(Streak::Target, 1.0, 5.0);
  log.accepted(Streak::Target);  // ends the target streak only, which has nothing unreported
  log.accepted(Streak::State);
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(3, d.result.count);
  checkEvent(EventId::StateRejected, 1.0, 0.0, 0.0, 1.0, d.records[0]);
  checkEvent(EventId::TargetRejected, 1.0, 0.0, 1.0, 5.0, d.records[1]);
  checkEvent(EventId::StateRejected, 2.0, 1.0, 0.0, 1.0, d.records[2]);
}

TEST(Events, AStreakEventDroppedByTheBoundIsReportedAtTheEnd) {
  EventLog log;
  log.beginStep(1, 1);
  for (std::size_t i = 0; i < kPerStep; ++i) {
    log.raise(EventId::CommandRejected, {});
  }
  log.rejected(Streak::State, 3.0, 1.0);  // the first of the streak: no room in this step
  log.beginStep(1, 2);
  log.accepted(Streak::State);
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(1, d.result.dropped);
  checkEvent(EventId::StateRejected, 1.0, 1.0, 3.0, 1.0, d.records[kPerStep]);
}

TEST(Events, ResetForgetsStreaksButKeepsUndrainedRecords) {
  EventLog log;
  log.beginStep(1, 1);
  log.rejected(Streak::State, 0.0, 1.0);
  log.rejected(Streak::State, 0.0, 2.0);
  log.reset();
  UNSIGNED_LONGS_EQUAL(1, log.pending());
  log.beginStep(2, 0);
  log.rejected(Streak::State, 0.0, 0.0);  // the first of a new streak
  log.accepted(Streak::State);            // nothing unreported: the old count is gone
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(2, d.result.count);
  UNSIGNED_LONGS_EQUAL(1, d.records[0].run);
  checkEvent(EventId::StateRejected, 1.0, 0.0, 0.0, 0.0, d.records[1]);
  UNSIGNED_LONGS_EQUAL(2, d.records[1].run);
}

TEST(Events, CommandResponsesBecomeAcceptedOrRejectedEvents) {
  EventLog log;
  log.beginStep(1, 1);
  acs::CommandResponse ok;
  ok.seq = 41;
  ok.opcode = 2;
  acs::raiseCommandEvent(log, ok);
  acs::CommandResponse bad = ok;
  bad.seq = 42;
  bad.status = acs::CommandStatus::BadArgument;
  bad.argument = 3;
  acs::raiseCommandEvent(log, bad);
  acs::CommandResponse unknown = ok;
  unknown.seq = 43;
  unknown.opcode = 900;
  unknown.status = acs::CommandStatus::UnknownOpcode;
  acs::raiseCommandEvent(log, unknown);
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(3, d.result.count);
  checkEvent(EventId::CommandAccepted, 41.0, 2.0, 0.0, 0.0, d.records[0]);
  checkEvent(EventId::CommandRejected, 42.0, 2.0, 2.0, 3.0, d.records[1]);
  checkEvent(EventId::CommandRejected, 43.0, 900.0, 1.0, 255.0, d.records[2]);
}

TEST(Events, GimbalEdgesRiseInOrderOfSeverityAndFallInReverse) {
  EventLog log;
  log.beginStep(1, 1);
  const std::uint32_t both = fault::kGimbalWarning | fault::kGimbalAlarm;
  acs::raiseGimbalEdges(log, 0, both | fault::kStateMissing, 1.5);
  acs::raiseGimbalEdges(log, both, both, 1.5);  // no edge
  acs::raiseGimbalEdges(log, both, fault::kGimbalWarning, 1.4);
  acs::raiseGimbalEdges(log, fault::kGimbalWarning, 0, 1.2);
  acs::raiseGimbalEdges(log, 0, both, 1.55);
  acs::raiseGimbalEdges(log, both, 0, 0.1);
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(8, d.result.count);
  checkEvent(EventId::GimbalWarningOn, 1.5, 0, 0, 0, d.records[0]);
  checkEvent(EventId::GimbalAlarmOn, 1.5, 0, 0, 0, d.records[1]);
  checkEvent(EventId::GimbalAlarmOff, 1.4, 0, 0, 0, d.records[2]);
  checkEvent(EventId::GimbalWarningOff, 1.2, 0, 0, 0, d.records[3]);
  checkEvent(EventId::GimbalWarningOn, 1.55, 0, 0, 0, d.records[4]);
  checkEvent(EventId::GimbalAlarmOn, 1.55, 0, 0, 0, d.records[5]);
  checkEvent(EventId::GimbalAlarmOff, 0.1, 0, 0, 0, d.records[6]);
  checkEvent(EventId::GimbalWarningOff, 0.1, 0, 0, 0, d.records[7]);
}

TEST(Events, ModeChangesAndTheirSafeDetails) {
  EventLog log;
  log.beginStep(1, 1);
  acs::ModeTransition t;
  t.from = Mode::Standby;
  t.to = Mode::Track;
  t.cause = ModeCause::Inputs;
  acs::raiseModeChange(log, t);
  t.from = Mode::Track;
  t.to = Mode::Safe;
  t.bad_in_row = 5;
  t.has_attitude = true;
  acs::raiseModeChange(log, t);
  t.from = Mode::Safe;
  t.to = Mode::Standby;
  t.cause = ModeCause::Command;
  t.steps_in_safe = 321;
  acs::raiseModeChange(log, t);
  t.from = Mode::Standby;  // no change
  acs::raiseModeChange(log, t);
  const Drained d = drain(log);
  UNSIGNED_LONGS_EQUAL(5, d.result.count);
  checkEvent(EventId::ModeChanged, 1.0, 0.0, 0.0, 0.0, d.records[0]);
  checkEvent(EventId::ModeChanged, 2.0, 1.0, 0.0, 0.0, d.records[1]);
  checkEvent(EventId::SafeEntered, 0.0, 5.0, 1.0, 0.0, d.records[2]);
  checkEvent(EventId::ModeChanged, 0.0, 2.0, 1.0, 0.0, d.records[3]);
  checkEvent(EventId::SafeExited, 0.0, 1.0, 321.0, 0.0, d.records[4]);
}
