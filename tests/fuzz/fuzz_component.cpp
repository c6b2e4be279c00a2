// libFuzzer target of the FSW component.
//
// Decodes arbitrary bytes into a ComponentConfig and a sequence of operations: states
// (valid, slightly off-unit, non-finite, raw bit patterns; new, repeated or older step
// numbers), missing states (nullptr), targets (valid, too short, non-finite, raw), resets,
// reconfigurations and bursts. Drives acs::AttitudeControlComponent directly or through
// acs::LockstepExecutive, and after every step checks the component contract
// (fsw/README.md, "Validation and modes") against an independent model that states the
// contract's numbers itself; any violation prints what broke and aborts:
//   - the torque is finite, and within the per-axis limit when the accepted configuration
//     is torque-limited; it is zero in SAFE before any valid state; it is held on a bad,
//     missing or ignored state outside SAFE;
//   - the mode moves only as the contract allows: STANDBY -> TRACK once a valid target was
//   accepted,
//     -> SAFE after (exactly when) 5 consecutive invalid or missing states, out of SAFE only
//     after 3 consecutive valid states, never TRACK -> STANDBY; reset/configure -> STANDBY;
//   - the counters (rejected states and targets, stale steps) never decrease except on a
//     reset, and count exactly what the model classifies; the fault bits say the same;
//   - through the executive, every output equals the one of a second component driven
//     directly by the executive's documented rules (a new run resets and re-applies the
//     target in force; a target is applied on the next step).
//
// Byte layout (every read past the end yields 0, so any input is valid):
//   header: driver byte (bit 0: executive; bit 1: configure the defaults first, so that a
//           rejected configuration keeps them), then a configuration (readConfig).
//   then operations until the input is exhausted, one byte each (readOp below).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "acs/component.hpp"
#include "acs/executive.hpp"
#include "support/outputs.hpp"
#include "support/rotations.hpp"

namespace {

using acs::AttitudeControlComponent;
using acs::ComponentConfig;
using acs::LockstepExecutive;
using acs::Mode;
using acs::Quat;
using acs::StateIn;
using acs::Status;
using StepOut = acs::AttitudeControlComponent::Out;
using acs::TargetIn;
using acs::Telemetry;
using acs::Vec3;
namespace fault = acs::fault;

using acs::kPi;
using acs::test::kInf;
using acs::test::kNaN;

// The contract's numbers, stated here and not read from acs/component.hpp, so that a changed
// threshold in the flight code is a violation instead of a changed model.
constexpr std::uint32_t kBadToSafe = 5;          //!< consecutive invalid or missing states
constexpr std::uint32_t kGoodToLeaveSafe = 3;    //!< consecutive valid states
constexpr double kQuatNormTolerance = 1e-3;      //!< | |q| - 1 | allowed in a state
constexpr double kMaxRate_rad_s = 10.0;          //!< |omega| of a state, |omega_d| of a target
constexpr double kMinTargetNorm = 0.5;           //!< |q_d| below it: rejected
constexpr double kMaxTargetAccel_rad_s2 = 10.0;  //!< |omega_dot_d| of a target

[[noreturn]] void violation(const char* what, std::uint64_t op) {
  std::fprintf(stderr, "fuzz_component: invariant violated at operation %llu: %s\n",
               static_cast<unsigned long long>(op), what);
  std::abort();
}

// ---- Decoding ---------------------------------------------------------------------------

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) {
      v = (v << 8) | byte();
    }
    return v;
  }

  double rawDouble() {
    const std::uint64_t bits = u64();
    double d = 0.0;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

  //! A real near `nominal` most of the time (factors 2^-6 … 2^6), else a special or raw value.
  double real(double nominal) {
    const std::uint8_t s = byte();
    if (s < 0xC0) {
      return nominal * std::exp2((static_cast<double>(s) - 96.0) / 16.0);
    }
    if (s >= 0xF0) {
      return rawDouble();
    }
    static constexpr double kSpecial[] = {0.0,
                                          -0.0,
                                          -1.0,
                                          kNaN,
                                          kInf,
                                          -kInf,
                                          acs::kMaxGain,
                                          acs::kMaxGain * (1.0 + 1e-15),
                                          std::numeric_limits<double>::min(),
                                          std::numeric_limits<double>::denorm_min(),
                                          std::numeric_limits<double>::max(),
                                          1e-300,
                                          1.0,
                                          10.0,
                                          1e6,
                                          -1e-6};
    const double v = kSpecial[(s - 0xC0) % (sizeof kSpecial / sizeof kSpecial[0])];
    return (s - 0xC0) >= 16 ? -v * nominal : v;
  }

  //! An angle in [-pi, pi) from one byte.
  double angle() { return (static_cast<double>(byte()) - 128.0) / 128.0 * kPi; }

  //! A unit quaternion from three angle bytes (3-2-1), built with Eigen only.
  Quat attitude() {
    const double roll = angle();
    const double pitch = angle() / 2.0;
    const double yaw = angle();
    return acs::test::euler321(roll, pitch, yaw);
  }

  //! A vector with components in [-limit, limit) from three bytes.
  Vec3 vector(double limit) {
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      v[i] = (static_cast<double>(byte()) - 128.0) / 128.0 * limit;
    }
    return v;
  }

  Vec3 realVector(double nominal) {
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      v[i] = real(nominal);
    }
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

ComponentConfig readConfig(Reader& in) {
  ComponentConfig c{};
  const std::uint8_t e = in.byte();
  // Two bits per enumeration: values 2 and 3 are out of range and must be rejected (the
  // error kind's 2, gimbal, by the ideal vehicle, which has no IMU).
  c.controller.error = static_cast<acs::ErrorKind>(e & 3U);
  c.controller.design_inertia = static_cast<acs::DesignInertia>((e >> 2U) & 3U);
  c.controller.gains = static_cast<acs::GainShape>((e >> 4U) & 3U);
  c.controller.feedback_linearization = ((e >> 6U) & 1U) != 0;
  c.controller.torque_limited = ((e >> 7U) & 1U) != 0;
  const std::uint8_t r = in.byte();
  c.reference.kind = static_cast<acs::ReferenceKind>(r & 3U);
  const bool inertia_gains = c.controller.gains == acs::GainShape::Inertia;
  c.controller.k_q = in.real(inertia_gains ? 0.25 : 50000.0);
  c.controller.k_w = in.real(inertia_gains ? 0.9 : 100000.0);
  if (c.controller.torque_limited) {
    c.controller.torque_limit_B = in.realVector(200.0);
  }
  if (c.reference.kind != acs::ReferenceKind::Step) {
    c.reference.slew_rate_max = in.real(0.35);
    c.reference.slew_accel_max = in.real(0.07);
  }
  return c;
}

struct Clock {
  std::uint32_t run = 1;
  std::uint64_t step = 0;
};

StateIn readState(Reader& in, Clock& clock) {
  const std::uint8_t m = in.byte();
  StateIn s;
  switch (m & 7U) {
    case 5:
      break;  // the same step again
    case 6:
      clock.step -= 1U + in.byte();
      break;  // older (wraps: very new)
    case 7:
      clock.step = in.u64();
      break;  // any step number
    default:
      clock.step += 1U;
      break;  // the next step
  }
  s.run = clock.run;
  s.step = clock.step;
  s.t_s = static_cast<double>(clock.step % (1ULL << 40U)) / 50.0;
  switch ((m >> 3U) & 7U) {
    case 4: {  // off-unit around the 1e-3 tolerance (up to ±2.5e-3)
      s.q_NB = in.attitude();
      s.q_NB.coeffs() *= 1.0 + (static_cast<double>(in.byte()) - 128.0) * 2e-5;
      s.omega_BN_B = in.vector(1.0);
      break;
    }
    case 5: {  // one non-finite or huge field
      s.q_NB = in.attitude();
      s.omega_BN_B = in.vector(1.0);
      const std::uint8_t f = in.byte();
      const double bad = (f & 0x80U) != 0 ? kInf : ((f & 0x40U) != 0 ? 1e300 : kNaN);
      const unsigned field = f % 8U;
      if (field < 4) {
        s.q_NB.coeffs()[field] = bad;
      } else if (field < 7) {
        s.omega_BN_B[field - 4] = bad;
      } else {
        s.t_s = bad;
      }
      break;
    }
    case 6: {  // raw
      s.q_NB.coeffs() = Eigen::Vector4d(in.real(0.5), in.real(0.5), in.real(0.5), in.real(0.5));
      s.omega_BN_B = in.realVector(1.0);
      s.t_s = in.real(10.0);
      break;
    }
    case 7: {  // valid attitude, rates up to 8 rad/s per axis (|omega| up to 13.9)
      s.q_NB = in.attitude();
      s.omega_BN_B = in.vector(8.0);
      break;
    }
    default: {  // valid
      s.q_NB = in.attitude();
      s.omega_BN_B = in.vector(0.2);
      break;
    }
  }
  return s;
}

TargetIn readTarget(Reader& in) {
  const std::uint8_t m = in.byte();
  TargetIn t;
  t.q_ND = in.attitude();
  switch (m & 7U) {
    case 3:
      t.q_ND.coeffs() *= static_cast<double>(in.byte()) / 128.0;
      break;  // |q| in [0, 2)
    case 4:
      t.omega_DN_D = in.vector(12.0);
      t.omega_dot_DN_D = in.vector(12.0);
      break;
    case 5:
      t.q_ND.coeffs()[in.byte() % 4U] = (m & 0x80U) != 0 ? kInf : kNaN;
      break;
    case 6:
      t.q_ND.coeffs() = Eigen::Vector4d(in.real(0.5), in.real(0.5), in.real(0.5), in.real(0.5));
      t.omega_DN_D = in.realVector(0.01);
      t.omega_dot_DN_D = in.realVector(0.001);
      break;
    case 7:
      t.omega_DN_D = in.vector(0.05);
      t.omega_dot_DN_D = in.vector(0.01);
      break;
    default:
      break;  // a rest attitude
  }
  return t;
}

// ---- The model of the contract ------------------------------------------------------------

enum class Input { Valid, Invalid, Missing, Ignored };

bool validTarget(const TargetIn& t) {
  const double norm = t.q_ND.norm();
  return std::isfinite(norm) && norm >= kMinTargetNorm && t.omega_DN_D.allFinite() &&
         t.omega_dot_DN_D.allFinite() && t.omega_DN_D.norm() <= kMaxRate_rad_s &&
         t.omega_dot_DN_D.norm() <= kMaxTargetAccel_rad_s2;
}

class Model {
 public:
  void configured(const ComponentConfig& config) {
    configured_ = true;
    config_ = config;
    reset();
  }

  void reset() {
    has_state_ = false;
    has_target_ = false;
    last_step_ = 0;
    bad_ = 0;
    good_ = 0;
    mode_ = Mode::Standby;
    counters_ = Telemetry{};
    torque_ = Vec3::Zero();
    fresh_ = true;
  }

  Input classify(const StateIn* s) const {
    if (s == nullptr) {
      return Input::Missing;
    }
    if (has_state_ && s->step <= last_step_) {
      return Input::Ignored;
    }
    const bool finite =
        std::isfinite(s->t_s) && s->q_NB.coeffs().allFinite() && s->omega_BN_B.allFinite();
    if (!finite || std::fabs(s->q_NB.norm() - 1.0) > kQuatNormTolerance ||
        !(s->omega_BN_B.norm() <= kMaxRate_rad_s)) {
      return Input::Invalid;
    }
    return Input::Valid;
  }

  //! Checks one step's output against the model, then advances the model.
  void check(const StateIn* s, const TargetIn* t, const StepOut& out, std::uint64_t op) {
    const Telemetry& tm = out.telemetry;
#ifdef ACS_FUZZ_TRACE  // replay one input with a trace: build with -DACS_FUZZ_TRACE
    std::fprintf(stderr, "op %llu state %s target %s: mode %d faults 0x%02x torque %g %g %g\n",
                 static_cast<unsigned long long>(op), s == nullptr ? "-" : "y",
                 t == nullptr ? "-" : "y", static_cast<int>(tm.mode),
                 static_cast<unsigned>(tm.faults), tm.torque_B.x(), tm.torque_B.y(),
                 tm.torque_B.z());
#endif
    if (!out.command.torque_B.allFinite() || !tm.torque_B.allFinite()) {
      violation("torque not finite", op);
    }
    if (tm.torque_B != out.command.torque_B) {
      violation("telemetry torque differs from the command", op);
    }
    if (!std::isfinite(tm.error_angle) || tm.error_angle < 0.0 || tm.error_angle > kPi + 1e-12) {
      violation("error angle outside [0, pi]", op);
    }
    if (s != nullptr && (tm.step != s->step || tm.run != s->run || out.command.step != s->step)) {
      violation("step or run not echoed", op);
    }
    if ((tm.faults & fault::kGimbalAlarm) != 0 && (tm.faults & fault::kGimbalWarning) == 0) {
      violation("gimbal alarm without warning", op);
    }
    if ((tm.faults & fault::kCycleSlip) != 0) {
      violation("step() set the executive's cycle-slip bit", op);
    }
    if (!configured_) {
      if (tm.faults != fault::kNotConfigured || tm.mode != Mode::Standby ||
          !out.command.torque_B.isZero(0.0) || tm.rejected_states != 0 ||
          tm.rejected_targets != 0 || tm.stale_steps != 0) {
        violation("an unconfigured component did something", op);
      }
      return;
    }
    if ((tm.faults & fault::kNotConfigured) != 0) {
      violation("configured, yet flagged not configured", op);
    }
    if (config_.controller.torque_limited) {
      const Vec3& limit = config_.controller.torque_limit_B;
      if (((out.command.torque_B.cwiseAbs() - limit).array() > 0.0).any()) {
        violation("torque above the per-axis limit", op);
      }
    }

    // Counters: exact, hence never decreasing.
    const Input input = classify(s);
    const bool target_valid = t != nullptr && validTarget(*t);
    Telemetry expected = counters_;
    expected.stale_steps += input == Input::Missing ? 1 : 0;
    expected.rejected_states += (input == Input::Invalid || input == Input::Ignored) ? 1 : 0;
    expected.rejected_targets += (t != nullptr && !target_valid) ? 1 : 0;
    if (tm.stale_steps < counters_.stale_steps || tm.rejected_states < counters_.rejected_states ||
        tm.rejected_targets < counters_.rejected_targets) {
      violation("a counter decreased without a reset", op);
    }
    if (tm.stale_steps != expected.stale_steps || tm.rejected_states != expected.rejected_states ||
        tm.rejected_targets != expected.rejected_targets) {
      violation("counters differ from the inputs", op);
    }
    const std::uint32_t input_bits =
        fault::kStateRejected | fault::kStateMissing | fault::kStateIgnored;
    const std::uint32_t expected_bits = (input == Input::Invalid ? fault::kStateRejected : 0U) |
                                        (input == Input::Missing ? fault::kStateMissing : 0U) |
                                        (input == Input::Ignored ? fault::kStateIgnored : 0U);
    if ((tm.faults & input_bits) != expected_bits ||
        ((tm.faults & fault::kTargetRejected) != 0) != (t != nullptr && !target_valid)) {
      violation("fault bits differ from the inputs", op);
    }
    if (out.answered != (s != nullptr && input != Input::Ignored)) {
      violation("answered flag wrong", op);
    }

    // Modes.
    const bool has_target = has_target_ || target_valid;
    std::uint32_t bad = bad_;
    std::uint32_t good = good_;
    if (input == Input::Valid) {
      ++good;
      bad = 0;
    } else if (input != Input::Ignored) {
      ++bad;
      good = 0;
    }
    const Mode before = mode_;
    const Mode after = tm.mode;
    if (input == Input::Ignored && after != before) {
      violation("an ignored state changed the mode", op);
    }
    if (after != before) {
      if (after == Mode::Safe && bad < kBadToSafe) {
        violation("SAFE before 5 consecutive invalid or missing states", op);
      }
      if (before == Mode::Safe && good < kGoodToLeaveSafe) {
        violation("left SAFE before 3 consecutive valid states", op);
      }
      if (after == Mode::Track && !has_target) {
        violation("TRACK without a valid target", op);
      }
      if (before == Mode::Track && after == Mode::Standby) {
        violation("TRACK -> STANDBY without a reset", op);
      }
    }
    if (input != Input::Ignored) {
      if (bad >= kBadToSafe && after != Mode::Safe) {
        violation("not SAFE after 5 consecutive invalid or missing states", op);
      }
      if (good >= kGoodToLeaveSafe && after == Mode::Safe) {
        violation("still SAFE after 3 consecutive valid states", op);
      }
      if (after != Mode::Safe && after != (has_target ? Mode::Track : Mode::Standby)) {
        violation("outside SAFE, the mode is not TRACK with a target, STANDBY without", op);
      }
    }

    // Torque rules of the modes.
    const bool has_state = has_state_ || input == Input::Valid;
    if (after == Mode::Safe && !has_state && !out.command.torque_B.isZero(0.0)) {
      violation("SAFE without any valid state, yet a torque", op);
    }
    if ((input == Input::Ignored || (after != Mode::Safe && input != Input::Valid)) &&
        out.command.torque_B != torque_) {
      violation("a bad, missing or ignored state did not hold the last torque", op);
    }
    if (after == Mode::Standby && fresh_ && input != Input::Valid && input != Input::Ignored &&
        !out.command.torque_B.isZero(0.0)) {
      violation("a torque before any valid state", op);
    }

    // Advance.
    if (input != Input::Ignored) {
      bad_ = bad;
      good_ = good;
    }
    if (input == Input::Valid) {
      has_state_ = true;
      last_step_ = s->step;
      fresh_ = false;
    }
    has_target_ = has_target;
    mode_ = after;
    counters_ = tm;
    torque_ = out.command.torque_B;
  }

  bool configured_flag() const { return configured_; }
  const ComponentConfig& config() const { return config_; }

 private:
  bool configured_ = false;
  ComponentConfig config_{};
  bool has_state_ = false;
  bool has_target_ = false;
  bool fresh_ = true;  //!< no valid state since the reset
  std::uint64_t last_step_ = 0;
  std::uint32_t bad_ = 0;
  std::uint32_t good_ = 0;
  Mode mode_ = Mode::Standby;
  Telemetry counters_{};
  Vec3 torque_ = Vec3::Zero();
};

bool sameConfig(const ComponentConfig& a, const ComponentConfig& b) {
  const auto same = [](double x, double y) {  // bitwise, so that NaN equals NaN
    return std::memcmp(&x, &y, sizeof x) == 0;
  };
  return a.controller.error == b.controller.error &&
         a.controller.feedback_linearization == b.controller.feedback_linearization &&
         a.controller.design_inertia == b.controller.design_inertia &&
         a.controller.gains == b.controller.gains && same(a.controller.k_q, b.controller.k_q) &&
         same(a.controller.k_w, b.controller.k_w) &&
         a.controller.torque_limited == b.controller.torque_limited &&
         same(a.controller.torque_limit_B.x(), b.controller.torque_limit_B.x()) &&
         same(a.controller.torque_limit_B.y(), b.controller.torque_limit_B.y()) &&
         same(a.controller.torque_limit_B.z(), b.controller.torque_limit_B.z()) &&
         a.reference.kind == b.reference.kind &&
         same(a.reference.slew_rate_max, b.reference.slew_rate_max) &&
         same(a.reference.slew_accel_max, b.reference.slew_accel_max);
}

// ---- Drivers ----------------------------------------------------------------------------

//! Configures the component and the model alike; checks that a rejection keeps the old one.
void configure(AttitudeControlComponent& fsw, Model& model, const ComponentConfig& config,
               std::uint64_t op) {
  const ComponentConfig before = fsw.config();
  const Status status = fsw.configure(config);
  const bool valid = acs::validControllerConfig(config.controller) &&
                     acs::validReferenceConfig(config.reference) &&
                     acs::IdealVehicle::validConfig(config);
  if ((status == Status::Ok) != valid) {
    violation("configure() disagrees with the validators", op);
  }
  if (status == Status::Ok) {
    model.configured(config);
    if (fsw.mode() != Mode::Standby) {
      violation("not STANDBY after configure()", op);
    }
  } else if (!sameConfig(fsw.config(), before)) {
    violation("a rejected configuration changed the configuration", op);
  }
}

//! Direct driving of the component; op bytes:
//!   low 3 bits 0-2: a state, 3: a missing state (bit 3: with a target, bit 4: two targets
//!   read, the last one passed), 4: reset, 5: reconfigure, 6: 1-16 missing states,
//!   7: 1-16 valid states.
void runDirect(Reader& in, AttitudeControlComponent& fsw, Model& model) {
  Clock clock;
  std::uint64_t op = 0;
  while (!in.empty()) {
    ++op;
    const std::uint8_t o = in.byte();
    const unsigned kind = o & 7U;
    if (kind == 4) {
      fsw.reset();
      if (model.configured_flag()) {
        model.reset();
      }
      if (fsw.mode() != Mode::Standby) {
        violation("not STANDBY after reset()", op);
      }
      continue;
    }
    if (kind == 5) {
      configure(fsw, model, readConfig(in), op);
      continue;
    }
    if (kind == 6 || kind == 7) {
      const unsigned n = 1U + (in.byte() & 15U);
      const StateIn base = kind == 7 ? readState(in, clock) : StateIn{};
      for (unsigned i = 0; i < n; ++i) {
        StateIn s = base;
        s.step = ++clock.step;
        s.t_s = static_cast<double>(clock.step % (1ULL << 40U)) / 50.0;
        const StateIn* sp = kind == 7 ? &s : nullptr;
        model.check(sp, nullptr, fsw.step(sp, nullptr), op);
      }
      continue;
    }
    StateIn s;
    const bool missing = kind == 3;
    if (!missing) {
      s = readState(in, clock);
    }
    TargetIn t;
    const bool with_target = (o & 0x08U) != 0;
    if (with_target) {
      t = readTarget(in);
      if ((o & 0x10U) != 0) {
        t = readTarget(in);
      }
    }
    const StateIn* sp = missing ? nullptr : &s;
    const TargetIn* tp = with_target ? &t : nullptr;
    model.check(sp, tp, fsw.step(sp, tp), op);
  }
}

//! Through the lockstep executive, with a shadow component driven by the executive's rules.
//! op bytes: low 3 bits 0-3: a state, 4: a missing state, 5: a target, 6: a new run,
//! 7: 1-16 missing states; bit 3 on a state: a target just before it.
void runExecutive(Reader& in, AttitudeControlComponent& fsw, AttitudeControlComponent& shadow,
                  Model& model) {
  LockstepExecutive executive(fsw);
  Clock clock;
  TargetIn in_force;
  bool has_target = false;
  bool pending = false;
  bool has_run = false;
  std::uint32_t run = 0;
  std::uint64_t op = 0;
  const auto stepBoth = [&](const StateIn* s, const StepOut& out) {
    const TargetIn* tp = pending ? &in_force : nullptr;
    pending = false;
    const StepOut expected = shadow.step(s, tp);
    if (const char* field = acs::test::firstDifference(expected, out)) {
      std::fprintf(stderr, "fuzz_component: the executive's output differs in %s\n", field);
      violation("the executive differs from its documented rules", op);
    }
    model.check(s, tp, out, op);
  };
  while (!in.empty()) {
    ++op;
    const std::uint8_t o = in.byte();
    const unsigned kind = o & 7U;
    if (kind == 5 || (kind < 4 && (o & 0x08U) != 0)) {
      in_force = readTarget(in);
      has_target = true;
      pending = true;
      executive.onTarget(in_force);
      if (kind == 5) {
        continue;
      }
    }
    if (kind == 6) {
      ++clock.run;
      continue;
    }
    if (kind == 4 || kind == 7) {
      const unsigned n = kind == 7 ? 1U + (in.byte() & 15U) : 1U;
      for (unsigned i = 0; i < n; ++i) {
        stepBoth(nullptr, executive.onMissingSample());
      }
      continue;
    }
    const StateIn s = readState(in, clock);
    if (!has_run || s.run != run) {
      shadow.reset();
      model.reset();
      run = s.run;
      has_run = true;
      pending = has_target;
    }
    const StepOut out = executive.onSample(s);
    if (out.telemetry.run != s.run) {
      violation("the executive answered another run", op);
    }
    stepBoth(&s, out);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const std::uint8_t driver = in.byte();
  AttitudeControlComponent fsw;
  Model model;
  const bool executive = (driver & 1U) != 0;
  if ((driver & 2U) != 0) {
    configure(fsw, model, ComponentConfig{}, 0);
  }
  const ComponentConfig config = readConfig(in);
  configure(fsw, model, config, 0);
  if (executive) {
    if (!model.configured_flag()) {
      return 0;  // the executive needs a configured component; covered by the direct driver
    }
    AttitudeControlComponent shadow;
    if (shadow.configure(fsw.config()) != Status::Ok) {
      violation("the shadow rejected an accepted configuration", 0);
    }
    runExecutive(in, fsw, shadow, model);
  } else {
    runDirect(in, fsw, model);
  }
  return 0;
}
