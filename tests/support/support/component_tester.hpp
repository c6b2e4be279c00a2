// A component fixture in the spirit of F´'s component tester: a configured component driven
// by samples, missing samples and targets, every output checked against the rules that hold
// for all of them, and named checks of the outputs (mode, fault bits, counters, telemetry,
// the commanded torque) that say what was expected and what came. A class template on the
// component type, so that it serves every vehicle: Component<IdealVehicle> (alias
// AttitudeControlComponent) and Component<CsmVehicle> alike.
//
//   acs::test::ComponentTester<acs::AttitudeControlComponent> h(componentConfig(kind));
//   const auto out = h.step(stateAt(0, q), &target);   // or h.missing()
//   CHECK_MODE(out, Mode::Track);
//   CHECK_FAULT(out, fault::kTargetRejected);
//   CHECK_COUNTER(out, rejected_targets, 1);
//   CHECK_TORQUE_REL(out, expected_torque_B, 1e-12);
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "acs/component.hpp"
#include "support/outputs.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

namespace acs::test {

template <class ComponentT>
class ComponentTester {
 public:
  using Component = ComponentT;
  using Sample = typename ComponentT::Sample;
  using Command = typename ComponentT::Command;
  using Out = typename ComponentT::Out;

  //! Configures the component; a rejected configuration fails the test at the caller.
  explicit ComponentTester(const ComponentConfig& config = ComponentConfig{},
                           const char* file = __builtin_FILE(), int line = __builtin_LINE())
      : config_(config) {
    UtestShell::getCurrent()->countCheck();
    if (component_.configure(config) != Status::Ok) {
      failAt("ComponentTester: the component rejected the configuration", file, at(line));
    }
  }

  //! One period with a sample (nullptr: none arrived) and maybe a new target.
  Out step(const Sample* sample, const TargetIn* target = nullptr,
           const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
    const Out out = component_.step(sample, target);
    checkEveryOutput(out, file, at(line));
    return out;
  }
  Out step(const Sample& sample, const TargetIn* target = nullptr,
           const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
    return step(&sample, target, file, line);
  }
  //! One period with ground commands, applied first at the step boundary, in order.
  Out step(const Sample& sample, std::initializer_list<CommandIn> commands,
           const TargetIn* target = nullptr, const char* file = __builtin_FILE(),
           int line = __builtin_LINE()) {
    const Out out = component_.step(&sample, target, commands.begin(), commands.size());
    checkEveryOutput(out, file, at(line));
    return out;
  }
  //! A period in which no sample arrived.
  Out missing(const TargetIn* target = nullptr, const char* file = __builtin_FILE(),
              int line = __builtin_LINE()) {
    return step(nullptr, target, file, line);
  }

  Component& component() { return component_; }
  const ComponentConfig& config() const { return config_; }

 private:
  static std::size_t at(int line) { return static_cast<std::size_t>(line); }

  //! The rules for every output: the vehicle's command rule (finite torque for the ideal one).
  static void checkEveryOutput(const Out& out, const char* file, std::size_t line) {
    using Traits = CommandTraits<Command>;
    UtestShell::getCurrent()->countCheck();
    if (!Traits::valid(out.command) || !Traits::reported(out.command, out.telemetry)) {
      failAt(StringFromFormat("the output of step %llu breaks the rule for every output: %s",
                              static_cast<unsigned long long>(out.telemetry.step), Traits::kRule),
             file, line);
    }
  }

  ComponentConfig config_;
  Component component_{};
};

//! The set bits of a fault word by name: "state-rejected|gimbal-warning", or "none".
inline SimpleString describeFaults(std::uint32_t faults) {
  SimpleString s;
  for (std::uint32_t bit = 1; bit != 0; bit <<= 1U) {
    if ((faults & bit) != 0) {
      s += SimpleString(s.isEmpty() ? "" : "|") + faultName(bit);
    }
  }
  return s.isEmpty() ? SimpleString("none") : s;
}

inline void checkMode(const Telemetry& t, Mode expected, const char* file, std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  if (t.mode != expected) {
    failAt(StringFromFormat("step %llu: telemetry.mode is %s, expected %s",
                            static_cast<unsigned long long>(t.step), modeName(t.mode),
                            modeName(expected)),
           file, line);
  }
}

//! The bits of `mask` in the fault word are `expected` (all of mask, none of it, or exactly).
inline void checkFaults(const Telemetry& t, std::uint32_t mask, std::uint32_t expected,
                        const char* file, std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  if ((t.faults & mask) != expected) {
    failAt(StringFromFormat(
               "step %llu: telemetry.faults is %s; expected %s set%s%s",
               static_cast<unsigned long long>(t.step), describeFaults(t.faults).asCharString(),
               describeFaults(expected).asCharString(), mask == expected ? "" : ", clear: ",
               mask == expected ? "" : describeFaults(mask & ~expected).asCharString()),
           file, line);
  }
}

inline void checkCounter(const char* name, const Telemetry& t, unsigned long long actual,
                         unsigned long long expected, const char* file, std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  if (actual != expected) {
    failAt(StringFromFormat("step %llu: telemetry.%s is %llu, expected %llu",
                            static_cast<unsigned long long>(t.step), name, actual, expected),
           file, line);
  }
}

template <class Out>
void checkAnswered(const Out& out, bool expected, const char* file, std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  if (out.answered != expected) {
    failAt(StringFromFormat("step %llu: answered is %s, expected %s",
                            static_cast<unsigned long long>(out.telemetry.step),
                            out.answered ? "true" : "false", expected ? "true" : "false"),
           file, line);
  }
}

//! Exactly the expected torque (for the ideal vehicle also the command's: checked each step).
inline void checkTorque(const Telemetry& t, const Vec3& expected, const char* file,
                        std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  if (t.torque_B != expected) {
    failAt(StringFromFormat("step %llu: telemetry.torque_B is %s, expected exactly %s",
                            static_cast<unsigned long long>(t.step),
                            describe(t.torque_B).asCharString(), describe(expected).asCharString()),
           file, line);
  }
}

template <class Out>
void checkSameOutput(const Out& expected, const Out& actual, const char* file, std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  if (const char* field = firstDifference(expected, actual)) {
    failAt(StringFromFormat("step %llu: the outputs differ in %s",
                            static_cast<unsigned long long>(actual.telemetry.step), field),
           file, line);
  }
}

}  // namespace acs::test

#define CHECK_MODE(out, mode) acs::test::checkMode((out).telemetry, (mode), __FILE__, __LINE__)
#define CHECK_FAULT(out, bit) \
  acs::test::checkFaults((out).telemetry, (bit), (bit), __FILE__, __LINE__)
#define CHECK_NO_FAULT(out, bit) \
  acs::test::checkFaults((out).telemetry, (bit), 0U, __FILE__, __LINE__)
//! The bit is set when `set` holds, clear otherwise.
#define CHECK_FAULT_IS(out, bit, set) \
  acs::test::checkFaults((out).telemetry, (bit), (set) ? (bit) : 0U, __FILE__, __LINE__)
//! Exactly these bits and no other.
#define CHECK_FAULTS(out, bits) \
  acs::test::checkFaults((out).telemetry, ~0U, (bits), __FILE__, __LINE__)
//! A counter or step of the telemetry, by its field name: CHECK_COUNTER(out, stale_steps, 3).
#define CHECK_COUNTER(out, field, expected)                                                     \
  acs::test::checkCounter(#field, (out).telemetry, (out).telemetry.field, (expected), __FILE__, \
                          __LINE__)
#define CHECK_ANSWERED(out) acs::test::checkAnswered((out), true, __FILE__, __LINE__)
#define CHECK_NOT_ANSWERED(out) acs::test::checkAnswered((out), false, __FILE__, __LINE__)
#define CHECK_TORQUE(out, expected) \
  acs::test::checkTorque((out).telemetry, (expected), __FILE__, __LINE__)
#define CHECK_TORQUE_REL(out, expected, rel) \
  CHECK_CLOSE_REL((expected), (out).telemetry.torque_B, (rel))
//! A vector field of the telemetry, by name: CHECK_TELEMETRY_REL(out, rate_error, e_w, 1e-12).
#define CHECK_TELEMETRY_REL(out, field, expected, rel) \
  CHECK_CLOSE_REL((expected), (out).telemetry.field, (rel))
#define CHECK_SAME_OUTPUT(expected, actual) \
  acs::test::checkSameOutput((expected), (actual), __FILE__, __LINE__)
