// Processor-in-the-loop test image for QEMU mps2-an500 (Arm Cortex-M7).
//
// 1. Start-up self-test: .data copied, .bss zeroed, static constructors run.
// 2. Closed loop on the target: the component and the plant (sim's RigidBodyPlant,
//    compiled into the image) fly the 90° roll step of trial 3 with the study's default
//    configuration for 20 s at 50 Hz. Every step prints the state and the commanded torque
//    as exact hex floats, and the step() stack use is measured by painting the stack and
//    held to its budget (fsw/README.md, "Target build": 1 KiB).
// 3. When a recorded-input table is compiled in (ACS_PIL_INPUTS_HEADER, format in
//    pil_inputs.hpp): the open loop over the host's recorded inputs (every torque printed
//    as hex floats) and the table's closed loops, plant and component on the target (every
//    state and torque printed). The host compares (acs-pil-record compare).
//
// Exit status 0 when the closed loop converged (|q ⊖ q_d| < 0.05° at t = 20 s) with finite
// torques and step() within its stack budget, the start-up self-test passed, every table run
// configured and every table closed loop completed with finite torques; non-zero otherwise.
#include <cmath>
#include <cstdint>

#include "acs/component.hpp"
#include "acs/sim/direct_link.hpp"
#include "acs/sim/plant.hpp"
#include "acs/so3.hpp"
#include "pil_inputs.hpp"
#include "pil_io.hpp"
#include "stack_meter.hpp"

#ifdef ACS_PIL_INPUTS_HEADER
#include ACS_PIL_INPUTS_HEADER
#endif

namespace {

using acs::target::Line;

// ---- start-up self-test -------------------------------------------------------------
// Initialized data (must be copied), zero data (must be cleared), and an object whose
// constructor runs from .init_array.
volatile std::uint32_t g_data_canary = 0xC0FFEE42U;
volatile std::uint32_t g_bss_canary;
struct InitCanary {
  InitCanary() { value = 0x5AFEU; }
  volatile std::uint32_t value;
};
InitCanary g_init_canary;

// The flight objects live in static storage, as in a flight image. The plant's
// constructor (it inverts J) runs from .init_array too.
acs::AttitudeControlComponent g_component;
acs::sim::RigidBodyPlant g_plant{acs::inertiaFull()};

constexpr double kH = 0.02;                   // [s] control period
constexpr std::uint64_t kSteps = 1000;        // t = 0 ... 20 s
constexpr double kPassDeg = 0.05;             // final geodesic error bound [deg]
constexpr std::uint32_t kStackPaint = 4096;   // [bytes] painted below the caller's sp
constexpr std::uint32_t kStackBudget = 1024;  // [bytes] one step() call tree
static_assert(kStackBudget < kStackPaint, "a call over the budget must still be seen whole");

void lineVec(Line& line, const acs::Vec3& v) {
  line.text(" ").hexDouble(v.x()).text(" ").hexDouble(v.y()).text(" ").hexDouble(v.z());
}

bool startupSelfTest() {
  const bool data = g_data_canary == 0xC0FFEE42U;
  const bool bss = g_bss_canary == 0U;
  const bool init = g_init_canary.value == 0x5AFEU;
  Line line;
  line.text("STARTUP data=").text(data ? "ok" : "BAD");
  line.text(" bss=").text(bss ? "ok" : "BAD");
  line.text(" init_array=").text(init ? "ok" : "BAD");
  line.emit();
  return data && bss && init;
}

void printSizes() {
  Line line;
  line.text("SIZEOF AttitudeControlComponent=").dec(sizeof(acs::AttitudeControlComponent));
  line.text(" StepOut=").dec(sizeof(acs::AttitudeControlComponent::Out));
  line.text(" StateIn=").dec(sizeof(acs::StateIn));
  line.text(" TargetIn=").dec(sizeof(acs::TargetIn));
  line.text(" RigidBodyPlant=").dec(sizeof(acs::sim::RigidBodyPlant));
  line.emit();
}

bool finite(const acs::Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

#ifdef ACS_PIL_STACK_BALLAST
// The stack canary image (acs_pil_stack_canary): a call that uses ACS_PIL_STACK_BALLAST
// bytes of stack inside the measured region, which the budget check must refuse.
[[gnu::noinline]] void stackBallast() {
  volatile std::uint8_t ballast[ACS_PIL_STACK_BALLAST];
  for (std::uint32_t i = 0; i < sizeof(ballast); ++i) {
    ballast[i] = static_cast<std::uint8_t>(i);
  }
}
#endif

// One measured call of step(): paint, call, read the high-water mark. The three calls
// are made from this one frame so they see the same stack pointer.
[[gnu::noinline]] acs::AttitudeControlComponent::Out measuredStep(const acs::StateIn* state,
                                                                  const acs::TargetIn* target,
                                                                  std::uint32_t& stack_bytes) {
  acs_stack_paint(kStackPaint);
#ifdef ACS_PIL_STACK_BALLAST
  stackBallast();
#endif
  acs::AttitudeControlComponent::Out out = g_component.step(state, target);
  stack_bytes = acs_stack_used(kStackPaint);
  return out;
}

bool closedLoop() {
  acs::ComponentConfig config;
  config.controller = acs::defaultControllerConfig(acs::GainShape::Scalar);
  const acs::Status status = g_component.configure(config);
  if (status != acs::Status::Ok) {
    Line().text("CL configure failed status=").dec(static_cast<unsigned>(status)).emit();
    return false;
  }

  acs::TargetIn target;
  target.seq = 1;
  target.q_ND = acs::fromEuler321({acs::kPi / 2.0, 0.0, 0.0});  // trial 3: roll 90°
  g_plant.setState(acs::sim::RigidBodyState{});                 // rest at the identity

  Line()
      .text("CL-BEGIN trial=3 roll=90deg error=manifold fl=on inertia=simplified ")
      .text("k_q=50000 k_w=100000 h=0.02 steps=1000")
      .emit();
  Line().text("CL-COLUMNS step qw qx qy qz wx wy wz ux uy uz").emit();

  bool ok = true;
  std::uint32_t stack_max = 0;
  acs::AttitudeControlComponent::Out out;
  for (std::uint64_t k = 0; k <= kSteps; ++k) {
    acs::StateIn state;
    state.run = 1;
    state.step = k;
    state.t_s = static_cast<double>(k) * kH;
    state.q_NB = g_plant.state().q_NB;
    state.omega_BN_B = g_plant.state().omega_BN_B;

    std::uint32_t stack_bytes = 0;
    out = measuredStep(&state, k == 0 ? &target : nullptr, stack_bytes);
    stack_max = stack_bytes > stack_max ? stack_bytes : stack_max;
    ok = ok && out.answered && finite(out.command.torque_B);

    Line line;
    line.text("CL ").dec(k);
    line.text(" ").hexDouble(state.q_NB.w()).text(" ").hexDouble(state.q_NB.x());
    line.text(" ").hexDouble(state.q_NB.y()).text(" ").hexDouble(state.q_NB.z());
    lineVec(line, state.omega_BN_B);
    lineVec(line, out.command.torque_B);
    line.emit();

    if (k < kSteps) {
      g_plant.advance(out.command.torque_B, kH);  // torque held over [t_k, t_k+1)
    }
  }

  const double error_deg = acs::angleBetween(g_plant.state().q_NB, target.q_ND) * acs::kDegPerRad;
  const bool converged = error_deg < kPassDeg;
  const bool tracking = out.telemetry.mode == acs::Mode::Track;
  {
    Line line;
    line.text("CL-FINAL t=20 error_deg=").fixed(error_deg, 9).text(" (").hexDouble(error_deg);
    line.text(") telemetry_error_rad=").hexDouble(out.telemetry.error_angle);
    line.emit();
  }
  {
    Line line;
    line.text("CL-FINAL torque_Nm=");
    lineVec(line, out.command.torque_B);
    line.text(" (")
        .fixed(out.command.torque_B.x(), 6)
        .text(", ")
        .fixed(out.command.torque_B.y(), 6);
    line.text(", ").fixed(out.command.torque_B.z(), 6).text(")");
    line.emit();
  }
  {
    Line line;
    line.text("CL-FINAL mode=").dec(static_cast<unsigned>(out.telemetry.mode));
    line.text(" faults=").hex32(out.telemetry.faults);
    line.text(" rejected_states=").dec(out.telemetry.rejected_states);
    line.text(" stale_steps=").dec(out.telemetry.stale_steps);
    line.emit();
  }
  const bool stack_ok = stack_max <= kStackBudget;
  Line()
      .text("STACK step() measured_max_bytes=")
      .dec(stack_max)
      .text(" painted=")
      .dec(kStackPaint)
      .text(" budget=")
      .dec(kStackBudget)
      .text(stack_ok ? " ok" : " OVER BUDGET")
      .emit();
  const bool pass = ok && converged && tracking && stack_ok;
  Line()
      .text("CL-RESULT ")
      .text(pass ? "PASS" : "FAIL")
      .text(" (error < 0.05 deg, finite torques, TRACK, step() stack <= 1024 B)")
      .emit();
  return pass;
}

#ifdef ACS_PIL_INPUTS_HEADER
acs::Quat quat(const double (&q)[4]) { return acs::Quat(q[0], q[1], q[2], q[3]); }
acs::Vec3 vec(const double (&v)[3]) { return acs::Vec3(v[0], v[1], v[2]); }

acs::ComponentConfig componentConfig(const acs::pil::RunConfig& run) {
  acs::ComponentConfig config;
  config.controller.error = run.error;
  config.controller.feedback_linearization = run.feedback_linearization;
  config.controller.design_inertia = run.design_inertia;
  config.controller.gains = run.gains;
  config.controller.k_q = run.k_q;
  config.controller.k_w = run.k_w;
  return config;
}

acs::TargetIn targetIn(const acs::pil::TargetRecord& t) {
  acs::TargetIn target;
  target.seq = t.seq;
  target.q_ND = quat(t.q_d);
  target.omega_DN_D = vec(t.omega_d);
  target.omega_dot_DN_D = vec(t.omega_dot_d);
  return target;
}

void printTable() {
  const acs::pil::Table& table = acs::pil::recorded::kTable;
  Line()
      .text("TABLE fingerprint=")
      .hex64(table.fingerprint)
      .text(" runs=")
      .dec(table.run_count)
      .text(" closed_loop=")
      .dec(table.closed_loop_count)
      .emit();
}

//! Configures the component for one run and prints the run's header line; true when accepted.
bool configureRun(const char* tag, std::uint32_t index, const char* name, std::uint64_t steps,
                  const acs::pil::RunConfig& config) {
  const acs::Status status = g_component.configure(componentConfig(config));
  Line()
      .text(tag)
      .dec(index)
      .text(" ")
      .text(name)
      .text(" steps=")
      .dec(steps)
      .text(" status=")
      .dec(static_cast<unsigned>(status))
      .emit();
  return status == acs::Status::Ok;
}

bool openLoop() {
  const acs::pil::Table& table = acs::pil::recorded::kTable;
  bool ok = true;
  for (std::uint32_t run_index = 0; run_index < table.run_count; ++run_index) {
    const acs::pil::Run& run = table.runs[run_index];
    if (!configureRun("OL-RUN ", run_index, run.name, run.step_count, run.config)) {
      ok = false;
      continue;
    }
    for (std::uint32_t i = 0; i < run.step_count; ++i) {
      const acs::pil::StepRecord& r = run.steps[i];
      acs::StateIn state;
      state.run = r.run;
      state.step = r.step;
      state.t_s = r.t_s;
      state.q_NB = quat(r.q);
      state.omega_BN_B = vec(r.omega);
      acs::TargetIn target;
      const bool has_target =
          r.target >= 0 && static_cast<std::uint32_t>(r.target) < run.target_count;
      if (has_target) {
        target = targetIn(run.targets[r.target]);
      }
      const acs::AttitudeControlComponent::Out out =
          g_component.step(r.present ? &state : nullptr, has_target ? &target : nullptr);
      Line line;
      line.text("OL ").dec(run_index).text(" ").dec(i).text(out.answered ? " 1" : " 0");
      lineVec(line, out.command.torque_B);
      line.emit();
    }
  }
  Line().text("OL-END runs=").dec(table.run_count).emit();
  return ok;
}

// The host's closed loop (sim::runTrial -> sim::runClosedLoop over a sim::DirectLink), on
// the target: the same link, the same plant, the same order of operations.
bool closedLoopRuns() {
  const acs::pil::Table& table = acs::pil::recorded::kTable;
  bool ok = true;
  for (std::uint32_t index = 0; index < table.closed_loop_count; ++index) {
    const acs::pil::ClosedLoopRun& run = table.closed_loop[index];
    if (!configureRun("CLT-RUN ", index, run.name, run.last_step + 1U, run.config)) {
      ok = false;
      continue;
    }
    acs::sim::DirectLink link(g_component);
    g_plant.setState(acs::sim::RigidBodyState{});  // rest at the identity
    bool completed = link.command(targetIn(run.target));
    std::uint64_t rows = 0;
    for (std::uint64_t k = 0; completed && k <= run.last_step; ++k) {
      acs::StateIn state;
      state.run = run.run;
      state.step = k;
      state.t_s = static_cast<double>(k) * run.h;
      state.q_NB = g_plant.state().q_NB;
      state.omega_BN_B = g_plant.state().omega_BN_B;
      acs::TorqueOut torque;
      if (!link.exchange(state, torque)) {
        completed = false;
        break;
      }
      ++rows;
      Line line;
      line.text("CLT ").dec(index).text(" ").dec(k);
      line.text(" ").hexDouble(state.q_NB.w()).text(" ").hexDouble(state.q_NB.x());
      line.text(" ").hexDouble(state.q_NB.y()).text(" ").hexDouble(state.q_NB.z());
      lineVec(line, state.omega_BN_B);
      lineVec(line, torque.torque_B);
      line.emit();
      ok = ok && finite(torque.torque_B);
      if (k < run.last_step) {
        g_plant.advance(torque.torque_B, run.h);  // torque held over [t_k, t_k+1)
      }
    }
    Line()
        .text("CLT-END ")
        .dec(index)
        .text(completed ? " completed=1" : " completed=0")
        .text(" steps=")
        .dec(rows)
        .emit();
    ok = ok && completed;
  }
  return ok;
}
#endif

}  // namespace

// Entered from the reset handler (startup.cpp); the return value is the exit status.
extern "C" int acs_image_main() {
  Line().text("ACS-PIL mps2-an500 cortex-m7 begin").emit();
  const bool startup = startupSelfTest();
  printSizes();
  const bool closed = closedLoop();
  bool open = true;
#ifdef ACS_PIL_INPUTS_HEADER
  printTable();
  open = openLoop();
  open = closedLoopRuns() && open;
#else
  Line().text("OL-SKIPPED no recorded-input table compiled in (ACS_PIL_INPUTS)").emit();
#endif
  const bool pass = startup && closed && open;
  Line().text("ACS-PIL ").text(pass ? "PASS" : "FAIL").emit();
  return pass ? 0 : 1;
}
