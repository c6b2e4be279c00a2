#include "acs/events.hpp"

#include "acs/dictionary_flight.hpp"
#include "acs/saturating.hpp"

namespace acs {

namespace {

constexpr EventId kStreakEvent[] = {EventId::StateRejected, EventId::TargetRejected};

double number(Mode mode) { return static_cast<double>(static_cast<std::uint8_t>(mode)); }
double number(ModeCause cause) { return static_cast<double>(static_cast<std::uint8_t>(cause)); }

}  // namespace

void EventLog::beginStep(std::uint32_t run, std::uint64_t step) {
  run_ = run;
  step_ = step;
  raised_in_step_ = 0;
}

bool EventLog::raise(EventId id, const EventValues& values) {
  if (raised_in_step_ >= EventLimits::kPerStep) {
    saturatingIncrement(dropped_);
    return false;
  }
  ++raised_in_step_;
  if (count_ == ring_.size()) {
    head_ = (head_ + 1) % ring_.size();  // the oldest makes room
    --count_;
    saturatingIncrement(overwritten_);
  }
  EventRecord& e = ring_[(head_ + count_) % ring_.size()];
  e.run = run_;
  e.step = step_;
  e.id = static_cast<std::uint16_t>(id);
  e.severity = dictionary::severityOf(id);
  e.values = values;
  ++count_;
  return true;
}

void EventLog::rejected(Streak streak, double reason, double detail) {
  StreakState& s = streaks_[static_cast<std::size_t>(streak)];
  saturatingIncrement(s.count);
  saturatingIncrement(s.unreported);
  s.reason = reason;
  s.detail = detail;
  if (s.count == 1 || s.count % EventLimits::kThrottleEvery == 0) {
    raiseStreak(streak, false);
  }
}

void EventLog::accepted(Streak streak) {
  StreakState& s = streaks_[static_cast<std::size_t>(streak)];
  if (s.unreported > 0) {
    raiseStreak(streak, true);
  }
  s = StreakState{};
}

void EventLog::raiseStreak(Streak streak, bool ended) {
  StreakState& s = streaks_[static_cast<std::size_t>(streak)];
  const EventValues values{static_cast<double>(s.count), ended ? 1.0 : 0.0, s.reason, s.detail};
  if (raise(kStreakEvent[static_cast<std::size_t>(streak)], values)) {
    s.unreported = 0;
  }
}

DrainResult EventLog::drain(EventBatch& out) {
  DrainResult result;
  for (std::size_t i = 0; i < count_; ++i) {
    out[i] = ring_[(head_ + i) % ring_.size()];
  }
  result.count = count_;
  result.overwritten = overwritten_;
  result.dropped = dropped_;
  if (overwritten_ > 0 || dropped_ > 0) {
    EventRecord& notice = out[result.count++];
    notice.run = run_;
    notice.step = step_;
    notice.id = static_cast<std::uint16_t>(EventId::EventsLost);
    notice.severity = dictionary::severityOf(EventId::EventsLost);
    notice.values = {static_cast<double>(overwritten_), static_cast<double>(dropped_), 0.0, 0.0};
  }
  head_ = 0;
  count_ = 0;
  overwritten_ = 0;
  dropped_ = 0;
  return result;
}

void EventLog::reset() { streaks_ = {}; }

void raiseCommandEvent(EventLog& log, const CommandResponse& r) {
  const double seq = static_cast<double>(r.seq);
  const double opcode = static_cast<double>(r.opcode);
  if (r.status == CommandStatus::Ok) {
    log.raise(EventId::CommandAccepted, {seq, opcode, 0.0, 0.0});
    return;
  }
  log.raise(EventId::CommandRejected,
            {seq, opcode, static_cast<double>(r.status), static_cast<double>(r.argument)});
}

void raiseGimbalEdges(EventLog& log, std::uint32_t previous_faults, std::uint32_t faults,
                      double pitch_rad) {
  const auto edge = [&](std::uint32_t bit, bool rising, EventId id) {
    const bool was = (previous_faults & bit) != 0;
    const bool is = (faults & bit) != 0;
    if (was != is && is == rising) {
      log.raise(id, {pitch_rad, 0.0, 0.0, 0.0});
    }
  };
  edge(fault::kGimbalWarning, true, EventId::GimbalWarningOn);
  edge(fault::kGimbalAlarm, true, EventId::GimbalAlarmOn);
  edge(fault::kGimbalAlarm, false, EventId::GimbalAlarmOff);
  edge(fault::kGimbalWarning, false, EventId::GimbalWarningOff);
}

void raiseModeChange(EventLog& log, const ModeTransition& t) {
  if (t.from == t.to) {
    return;
  }
  log.raise(EventId::ModeChanged, {number(t.to), number(t.from), number(t.cause), 0.0});
  if (t.to == Mode::Safe) {
    log.raise(EventId::SafeEntered, {number(t.cause), static_cast<double>(t.bad_in_row),
                                     t.has_attitude ? 1.0 : 0.0, 0.0});
  } else if (t.from == Mode::Safe) {
    log.raise(EventId::SafeExited,
              {number(t.to), number(t.cause), static_cast<double>(t.steps_in_safe), 0.0});
  }
}

}  // namespace acs
