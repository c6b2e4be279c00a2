// The csm vehicle of the component (fsw/README.md, "The CSM vehicle"): IMU samples checked
// and turned into the attitude of their counts, the rate observer fed with the jets that
// answered the previous sample, the jets out, and the component's rules (rejections counted,
// SAFE, gimbal flags) on this vehicle. Expected attitudes come from Eigen's rotation
// matrices, expected torques from the jet table's r × F, expected estimates from a
// RateObserver of the test's own fed by hand.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "acs/csm_gains.hpp"
#include "acs/csm_vehicle.hpp"
#include "acs/rcs.hpp"
#include "acs/so3.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::ComponentConfig;
using acs::CsmDapComponent;
using acs::CsmVehicle;
using acs::Estimate;
using acs::ImuSample;
using acs::JetCommand;
using acs::Mode;
using acs::Quat;
using acs::StateRejectReason;
using acs::Status;
using acs::Vec3;
namespace fault = acs::fault;
namespace rcs = acs::rcs;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCount = 2.0 * kPi / 32768.0;  //!< [rad] one CDU count
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ImuSample sample(std::uint64_t step, std::int32_t oga, std::int32_t iga, std::int32_t mga,
                 bool valid = true) {
  ImuSample s;
  s.run = 3;
  s.step = step;
  s.t_s = static_cast<double>(step) * 0.1;
  s.oga_cnt = oga;
  s.iga_cnt = iga;
  s.mga_cnt = mga;
  s.valid = valid;
  return s;
}

//! q_PB of the counts: R = Ry(IGA) Rz(MGA) Rx(OGA), by Eigen.
Quat gimbalQuat(const ImuSample& s) {
  return Quat(Eigen::AngleAxisd(s.iga_cnt * kCount, Vec3::UnitY()) *
              Eigen::AngleAxisd(s.mga_cnt * kCount, Vec3::UnitZ()) *
              Eigen::AngleAxisd(s.oga_cnt * kCount, Vec3::UnitX()));
}

Quat platform() {  // 3-2-1 (-40°, 10°, 26°), by Eigen
  const double d = kPi / 180.0;
  return Quat(Eigen::AngleAxisd(26.0 * d, Vec3::UnitZ()) *
              Eigen::AngleAxisd(10.0 * d, Vec3::UnitY()) *
              Eigen::AngleAxisd(-40.0 * d, Vec3::UnitX()));
}

ComponentConfig csmConfig(const Quat& q_NP = Quat::Identity()) {
  ComponentConfig c;
  c.controller = acs::csm::controllerConfig(acs::ErrorKind::Manifold);
  c.reference = acs::csm::referenceConfig();
  c.csm.q_NP = q_NP;
  return c;
}

CsmVehicle configured(const ComponentConfig& c = csmConfig()) {
  CHECK(CsmVehicle::validConfig(c));
  CsmVehicle v;
  v.configure(c);
  return v;
}

acs::RateObserver referenceObserver() {
  acs::RateObserver o;
  acs::RateObserverConfig c;  // simplified J_m, 0.1 s: what the csm config gives
  o.configure(c);
  return o;
}

//! H and M of a command's jets, from the table's r × F (what the observer must be fed).
acs::JetImpulse effectOf(const JetCommand& c) {
  return acs::jetImpulse(c.on_ticks, acs::jetTorques(rcs::nominalJets()));
}

bool allOff(const JetCommand& c) {
  for (std::uint16_t ticks : c.on_ticks) {
    if (ticks != 0) {
      return false;
    }
  }
  return true;
}

acs::TargetIn targetAt(const Quat& q_ND) {
  acs::TargetIn t;
  t.seq = 1;
  t.q_ND = q_ND;
  return t;
}

const Vec3 kYawDemand(0.0, 0.0, 1e5);  // [N·m] beyond the authority: saturates

//! The csm configuration on step references: a target is commanded whole, so the law fires at
//! once.
void configureOnSteps(CsmDapComponent& dap) {
  ComponentConfig c = csmConfig();
  c.reference.kind = acs::ReferenceKind::Step;
  CHECK(dap.configure(c) == Status::Ok);
}

}  // namespace

TEST_GROUP(CsmVehicle){};

TEST(CsmVehicle, TheFirstValidSampleGivesTheAttitudeOfItsCountsWithThePlatformAndZeroRate) {
  CsmVehicle v = configured(csmConfig(platform()));
  const ImuSample s = sample(12, 1234, -2345, 3456);
  Estimate e;
  CHECK_FALSE(v.accept(s, e).has_value());
  // q_NB = q_NP ⊗ q_PB: rounding of two products of unit quaternions.
  DOUBLES_EQUAL(0.0, acs::angleBetween(e.q_NB, platform() * gimbalQuat(s)), 1e-14);
  CHECK(e.omega_BN_B == Vec3::Zero());
  DOUBLES_EQUAL(3456 * kCount, e.gimbal_rad, 1e-15);
  DOUBLES_EQUAL(s.t_s, e.t_s, 0.0);  // passed through
}

TEST(CsmVehicle, AnAlmostUnitAlignmentIsRenormalized) {
  ComponentConfig c = csmConfig(platform());
  c.csm.q_NP.coeffs() *= 1.0009;  // within the 1e-3 tolerance of states
  CsmVehicle v = configured(c);
  Estimate e;
  const ImuSample s = sample(0, 100, 200, 300);
  CHECK_FALSE(v.accept(s, e).has_value());
  DOUBLES_EQUAL(1.0, e.q_NB.norm(), 1e-15);
  DOUBLES_EQUAL(0.0, acs::angleBetween(e.q_NB, platform() * gimbalQuat(s)), 1e-14);
}

TEST(CsmVehicle, InvalidSamplesSayWhyAndBoundaryCountsAreAccepted) {
  struct Case {
    ImuSample s;
    StateRejectReason reason;
  };
  ImuSample nan_time = sample(1, 0, 0, 0);
  nan_time.t_s = kNaN;
  ImuSample inf_time = sample(1, 0, 0, 0);
  inf_time.t_s = std::numeric_limits<double>::infinity();
  const Case bad[] = {
      {sample(1, 10, 20, 30, false), StateRejectReason::ImuInvalid},
      {sample(1, 16384, 0, 0), StateRejectReason::CountOutOfRange},
      {sample(1, 0, -16385, 0), StateRejectReason::CountOutOfRange},
      {sample(1, 0, 0, 8193), StateRejectReason::CountOutOfRange},
      {sample(1, 0, 0, -8193), StateRejectReason::CountOutOfRange},
      {nan_time, StateRejectReason::NonFinite},
      {inf_time, StateRejectReason::NonFinite},
  };
  for (const Case& c : bad) {
    CsmVehicle v = configured();
    Estimate e;
    const auto reason = v.accept(c.s, e);
    CHECK(reason.has_value());
    ENUMS_EQUAL_INT(c.reason, *reason);
  }
  for (const ImuSample& s : {sample(1, 16383, -16384, 8192), sample(1, -16384, 16383, -8192)}) {
    CsmVehicle v = configured();
    Estimate e;
    CHECK_FALSE(v.accept(s, e).has_value());
  }
}

// The observer is advanced over each period with the jets of the command that answered the
// sample before; periods without a sample (no command sent) and after a bad one (no firing)
// coast.
TEST(CsmVehicle, TheObserverIsFedTheJetsThatAnsweredThePreviousSample) {
  CsmVehicle v = configured();
  acs::RateObserver ref = referenceObserver();
  Estimate e;
  const ImuSample s[] = {sample(0, 0, 0, 0), sample(1, 3, -2, 4), sample(4, 9, -5, 12),
                         sample(5, 0, 0, 0, false), sample(6, 14, -8, 19)};
  CHECK_FALSE(v.accept(s[0], e).has_value());
  ref.correct(gimbalQuat(s[0]));
  const JetCommand c0 = v.actuate(Vec3(300.0, -900.0, 1200.0));
  CHECK_FALSE(allOff(c0));

  CHECK_FALSE(v.accept(s[1], e).has_value());
  ref.propagate(effectOf(c0));
  ref.correct(gimbalQuat(s[1]));
  DOUBLES_EQUAL(0.0, (e.omega_BN_B - ref.rate()).norm(), 1e-18);
  CHECK(e.omega_BN_B.norm() > 1e-4);  // the pulse is seen at once
  const JetCommand c1 = v.actuate(kYawDemand);

  // Steps 2 and 3 bring no sample: the component holds (no firing, nothing sent).
  CHECK(allOff(v.hold(c1)));
  CHECK(allOff(v.hold(c1)));
  CHECK_FALSE(v.accept(s[2], e).has_value());
  ref.propagate(effectOf(c1));
  ref.propagate(acs::JetImpulse{});
  ref.propagate(acs::JetImpulse{});
  ref.correct(gimbalQuat(s[2]));
  DOUBLES_EQUAL(0.0, (e.omega_BN_B - ref.rate()).norm(), 1e-18);
  DOUBLES_EQUAL(0.0, acs::angleBetween(e.q_NB, ref.attitude()), 1e-15);
  const JetCommand c4 = v.actuate(-kYawDemand);

  // Step 5 is invalid: the observer dead-reckons and the answer fires nothing.
  CHECK(v.accept(s[3], e).has_value());
  CHECK(allOff(v.hold(c4)));
  CHECK_FALSE(v.accept(s[4], e).has_value());
  ref.propagate(effectOf(c4));
  ref.propagate(acs::JetImpulse{});
  ref.correct(gimbalQuat(s[4]));
  DOUBLES_EQUAL(0.0, (e.omega_BN_B - ref.rate()).norm(), 1e-18);
}

TEST(CsmVehicle, AGapLongerThanTheCoastLimitRestartsTheObserver) {
  for (std::uint64_t gap : {CsmVehicle::kMaxCoastPeriods, CsmVehicle::kMaxCoastPeriods + 1}) {
    CsmVehicle v = configured();
    Estimate e;
    CHECK_FALSE(v.accept(sample(0, 0, 0, 0), e).has_value());
    v.actuate(kYawDemand);
    const ImuSample later = sample(gap, 50, 60, 70);
    CHECK_FALSE(v.accept(later, e).has_value());
    if (gap > CsmVehicle::kMaxCoastPeriods) {
      CHECK(e.omega_BN_B == Vec3::Zero());  // initialized afresh from the measurement
      DOUBLES_EQUAL(0.0, acs::angleBetween(e.q_NB, gimbalQuat(later)), 1e-15);
    } else {
      CHECK(e.omega_BN_B.norm() > 1e-3);  // dead-reckoned the full-period yaw pulse
    }
  }
}

TEST(CsmVehicle, TheTorqueOfACommandIsThePeriodAverageOfItsJets) {
  const CsmVehicle v = configured();
  JetCommand c;
  const std::uint16_t ticks[rcs::kJets] = {23, 0, 160, 0, 0, 57, 0, 99, 0, 0, 23, 0, 131, 0, 0, 44};
  Vec3 expected = Vec3::Zero();
  const rcs::JetTable jets = rcs::nominalJets();
  for (int j = 0; j < rcs::kJets; ++j) {
    c.on_ticks[static_cast<std::size_t>(j)] = ticks[j];
    const rcs::Jet& jet = jets[static_cast<std::size_t>(j)];
    expected += (ticks[j] * 0.000625 / 0.1) * jet.r_B.cross(444.8 * jet.d_B);
  }
  const Vec3 u = v.torqueOf(c);
  DOUBLES_EQUAL(0.0, (u - expected).norm(), 1e-12 * expected.norm());
  CHECK(v.torqueOf(JetCommand{}) == Vec3::Zero());
}

// A saturating yaw demand fires the B/D couple and (for the 7.25° cross term) the A/C couple
// for whole periods: four jets on, four starts, then none while they stay on; after a period
// off they start again.
TEST(CsmVehicle, JetsOnAndStartsAreCounted) {
  CsmVehicle v = configured();
  acs::Telemetry t;
  for (int k = 0; k < 10; ++k) {
    v.actuate(kYawDemand);
    v.countFirings(t);
    UNSIGNED_LONGS_EQUAL(4, t.jets_on);
    UNSIGNED_LONGS_EQUAL(4, t.jet_firings);
  }
  v.off();
  v.countFirings(t);
  UNSIGNED_LONGS_EQUAL(0, t.jets_on);
  UNSIGNED_LONGS_EQUAL(4, t.jet_firings);
  v.actuate(kYawDemand);
  v.countFirings(t);
  UNSIGNED_LONGS_EQUAL(8, t.jet_firings);
}

TEST(CsmVehicle, AnInvalidConfigurationIsRefusedAndTheIdealVehicleIgnoresIt) {
  ComponentConfig bad[4] = {csmConfig(), csmConfig(), csmConfig(), csmConfig()};
  bad[0].csm.q_NP.coeffs() *= 0.5;
  bad[1].csm.q_NP.coeffs()[2] = kNaN;
  bad[2].csm.observer.zeta = 0.0;
  bad[3].csm.jets.deadband_Nm = -1.0;
  for (const ComponentConfig& c : bad) {
    CsmDapComponent dap;
    ENUMS_EQUAL_INT(Status::InvalidVehicle, dap.configure(c));
    acs::AttitudeControlComponent ideal;
    ENUMS_EQUAL_INT(Status::Ok, ideal.configure(c));
  }
}

TEST_GROUP(CsmDap){};

// Bad IMU samples are rejected and counted like bad states, answered with no firing, five
// in a row enter SAFE, where with the IMU lost every jet stays off; the IMU loss is one event.
TEST(CsmDap, InvalidSamplesAreCountedAnsweredWithNoFiringAndLeadToSafeWithJetsOff) {
  CsmDapComponent dap;
  configureOnSteps(dap);
  const acs::TargetIn target = targetAt(acs::Exp(Vec3(0.0, 0.0, 30.0 * kPi / 180.0)));
  const ImuSample first = sample(0, 0, 0, 0);
  auto out = dap.step(&first, &target);
  CHECK(out.answered);
  ENUMS_EQUAL_INT(Mode::Track, out.telemetry.mode);
  CHECK_FALSE(allOff(out.command));
  CHECK(out.telemetry.jets_on > 0);
  const ImuSample bad[] = {sample(1, 16384, 0, 0),    sample(2, 0, 0, 0, false),
                           sample(3, 0, 0, 0, false), sample(4, 0, 0, 0, false),
                           sample(5, 0, 0, 0, false), sample(6, 0, 0, 0, false),
                           sample(7, 0, 0, 0, false)};
  std::uint32_t rejected = 0;
  for (const ImuSample& s : bad) {
    out = dap.step(&s, nullptr);
    ++rejected;
    CHECK(out.answered);
    CHECK(allOff(out.command));
    UNSIGNED_LONGS_EQUAL(0, out.telemetry.jets_on);
    CHECK(out.telemetry.torque_B == Vec3::Zero());
    CHECK((out.telemetry.faults & fault::kStateRejected) != 0);
    UNSIGNED_LONGS_EQUAL(rejected, out.telemetry.rejected_states);
    ENUMS_EQUAL_INT(rejected >= 5 ? Mode::Safe : Mode::Track, out.telemetry.mode);
  }
  acs::EventBatch events;
  const acs::DrainResult drained = dap.drainEvents(events);
  int lost = 0;
  for (std::size_t i = 0; i < drained.count; ++i) {
    lost += events[i].id == static_cast<std::uint16_t>(acs::EventId::ImuLost) ? 1 : 0;
  }
  LONGS_EQUAL(1, lost);
}

// SAFE with a valid attitude damps the estimated rate through the jets (ground asked SAFE);
// the first invalid sample in SAFE turns every jet off.
TEST(CsmDap, SafeWithAValidAttitudeDampsTheEstimatedRateThroughTheJets) {
  CsmDapComponent dap;
  configureOnSteps(dap);
  const acs::TargetIn target = targetAt(acs::Exp(Vec3(0.0, 0.0, 30.0 * kPi / 180.0)));
  std::uint64_t k = 0;
  for (; k < 5; ++k) {  // saturated yaw pulses; the counts follow the turn roughly
    const ImuSample s = sample(k, 0, 0, static_cast<std::int32_t>(2 * k * k));
    dap.step(&s, k == 0 ? &target : nullptr);
  }
  acs::CommandIn safe;
  safe.seq = 1;
  safe.opcode = static_cast<std::uint16_t>(acs::Opcode::SetMode);
  safe.args[0] = 2.0;
  const ImuSample s = sample(k++, 0, 0, 50);
  const auto out = dap.step(&s, nullptr, &safe, 1);
  ENUMS_EQUAL_INT(Mode::Safe, out.telemetry.mode);
  const Vec3 omega = dap.vehicle().observer().rate();
  CHECK(omega.norm() > 1e-3);
  CHECK(out.telemetry.jets_on > 0);
  CHECK(out.telemetry.torque_B.dot(omega) < 0.0);  // against the rate
  const ImuSample lost = sample(k++, 0, 0, 0, false);
  const auto off = dap.step(&lost, nullptr);
  ENUMS_EQUAL_INT(Mode::Safe, off.telemetry.mode);
  CHECK(allOff(off.command));
}

// The 70°/85° flags come from the measured MGA, not from the 3-2-1 pitch: with IGA = 0 the
// attitude is Rz(MGA) Rx(OGA), whose 3-2-1 pitch is 0.
TEST(CsmDap, GimbalFlagsFollowTheMiddleGimbalAngle) {
  struct Case {
    double mga_deg;
    std::uint32_t flags;
  };
  const Case cases[] = {{69.0, 0U},
                        {71.0, fault::kGimbalWarning},
                        {-71.0, fault::kGimbalWarning},
                        {86.0, fault::kGimbalWarning | fault::kGimbalAlarm}};
  for (const Case& g : cases) {
    CsmDapComponent dap;
    CHECK(dap.configure(csmConfig()) == Status::Ok);
    const auto mga = static_cast<std::int32_t>(std::lround(g.mga_deg * kPi / 180.0 / kCount));
    const ImuSample s = sample(0, 1000, 0, mga);
    DOUBLES_EQUAL(0.0, acs::toEuler321(gimbalQuat(s)).pitch, 1e-12);
    const auto out = dap.step(&s, nullptr);
    UNSIGNED_LONGS_EQUAL(g.flags,
                         out.telemetry.faults & (fault::kGimbalWarning | fault::kGimbalAlarm));
  }
}

TEST(CsmDap, ResetForgetsTheEstimate) {
  CsmDapComponent dap;
  configureOnSteps(dap);
  const acs::TargetIn target = targetAt(acs::Exp(Vec3(0.0, 0.0, 0.5)));
  for (std::uint64_t k = 0; k < 4; ++k) {
    const ImuSample s = sample(k, 0, 0, 0);
    dap.step(&s, k == 0 ? &target : nullptr);
  }
  CHECK(dap.vehicle().observer().rate().norm() > 1e-4);
  dap.reset();
  CHECK_FALSE(dap.vehicle().observer().initialized());
  const ImuSample s = sample(0, 7, 8, 9);
  const auto out = dap.step(&s, nullptr);
  CHECK(out.telemetry.omega_est_B == Vec3::Zero());
  UNSIGNED_LONGS_EQUAL(0, out.telemetry.jet_firings);
}

// omega_est_B is the observer's rate on a step the law ran on; a missing or invalid sample
// (the observer then coasts) carries zero and law_valid 0, not the last step's estimate.
TEST(CsmDap, TheLawsFieldsAreZeroOnAStepWithoutTheLaw) {
  CsmDapComponent dap;
  configureOnSteps(dap);
  const acs::TargetIn target = targetAt(acs::Exp(Vec3(0.0, 0.0, 0.5)));
  acs::CsmDapComponent::Out out;
  for (std::uint64_t k = 0; k < 4; ++k) {
    const ImuSample s = sample(k, 0, 0, 0);
    out = dap.step(&s, k == 0 ? &target : nullptr);
  }
  UNSIGNED_LONGS_EQUAL(1, out.telemetry.law_valid);
  CHECK(out.telemetry.omega_est_B == dap.vehicle().observer().rate());
  CHECK(out.telemetry.omega_est_B.norm() > 1e-4);
  CHECK(out.telemetry.error_angle > 0.4);  // 0.5 rad to go, less the little turned
  const ImuSample lost = sample(4, 0, 0, 0, false);
  for (const ImuSample* s : {static_cast<const ImuSample*>(nullptr), &lost}) {
    out = dap.step(s, nullptr);
    ENUMS_EQUAL_INT(Mode::Track, out.telemetry.mode);
    UNSIGNED_LONGS_EQUAL(0, out.telemetry.law_valid);
    CHECK(out.telemetry.omega_est_B == Vec3::Zero());
    CHECK(out.telemetry.attitude_error == Vec3::Zero());
    CHECK(out.telemetry.rate_error == Vec3::Zero());
    DOUBLES_EQUAL(0.0, out.telemetry.error_angle, 0.0);
  }
}

namespace {
//! The IMU_LOST records of the events raised since the last drain.
std::vector<acs::EventRecord> imuLostEvents(CsmDapComponent& dap) {
  acs::EventBatch events;
  const acs::DrainResult drained = dap.drainEvents(events);
  std::vector<acs::EventRecord> lost;
  for (std::size_t i = 0; i < drained.count; ++i) {
    if (events[i].id == static_cast<std::uint16_t>(acs::EventId::ImuLost)) {
      lost.push_back(events[i]);
    }
  }
  return lost;
}

acs::CommandIn clearCounters(std::uint32_t seq) {
  acs::CommandIn c;
  c.seq = seq;
  c.opcode = static_cast<std::uint16_t>(acs::Opcode::ClearCounters);
  return c;
}
}  // namespace

// The vehicle raises IMU_LOST, once a run, with the MGA and step of the last valid sample;
// a new run (reset) may raise it again.
TEST(CsmDap, ImuLostCarriesTheLastValidSampleOnceARun) {
  CsmDapComponent dap;
  CHECK(dap.configure(csmConfig()) == Status::Ok);
  constexpr std::int32_t kMga = 1000;
  for (int run = 0; run < 2; ++run) {
    const ImuSample good = sample(4, 0, 0, kMga);
    dap.step(&good, nullptr);
    for (std::uint64_t k = 5; k < 8; ++k) {
      const ImuSample lost = sample(k, 0, 0, 0, false);
      dap.step(&lost, nullptr);
    }
    const std::vector<acs::EventRecord> events = imuLostEvents(dap);
    UNSIGNED_LONGS_EQUAL(1, events.size());
    DOUBLES_EQUAL(kMga * kCount, events[0].values[0], 1e-15);
    DOUBLES_EQUAL(4.0, events[0].values[1], 0.0);
    UNSIGNED_LONGS_EQUAL(5, events[0].step);  // the first sample that said so
    dap.reset();
  }
}

// CLEAR_COUNTERS zeroes the vehicle's jet_firings too; a period without a sample fires none,
// so the count stays zero after it.
TEST(CsmDap, ClearCountersZeroesTheJetFirings) {
  CsmDapComponent dap;
  configureOnSteps(dap);
  const acs::TargetIn target = targetAt(acs::Exp(Vec3(0.0, 0.0, 0.5)));
  const ImuSample s = sample(0, 0, 0, 0);
  CHECK(dap.step(&s, &target).telemetry.jet_firings > 0);
  const acs::CommandIn clear = clearCounters(1);
  const auto out = dap.step(nullptr, nullptr, &clear, 1);
  ENUMS_EQUAL_INT(acs::CommandStatus::Ok, out.responses[0].status);
  UNSIGNED_LONGS_EQUAL(0, out.telemetry.jet_firings);
}

acs::CommandIn setJetEnable(std::uint32_t seq, double mask) {
  acs::CommandIn c;
  c.seq = seq;
  c.opcode = static_cast<std::uint16_t>(acs::Opcode::SetJetEnable);
  c.args[0] = mask;
  return c;
}

// SET_JET_ENABLE on the csm: the selection of the same step fires none of the disabled jets
// (pitch's A1 off: C2 alone); a new run enables them all again.
TEST(CsmDap, SetJetEnableKeepsTheDisabledJetsOffFromThisStep) {
  CsmDapComponent dap;
  configureOnSteps(dap);
  const acs::TargetIn target = targetAt(acs::Exp(Vec3(0.0, 0.5, 0.0)));  // a pitch step
  const ImuSample s0 = sample(0, 0, 0, 0);
  const std::size_t a1 = rcs::jetIndex(0, 1);
  const std::size_t c2 = rcs::jetIndex(2, 2);
  CHECK(dap.step(&s0, &target).command.on_ticks[a1] > 0);
  const acs::CommandIn off_a1 = setJetEnable(1, 0xFFFF - 1);
  const ImuSample s1 = sample(1, 0, 0, 0);
  const auto out = dap.step(&s1, nullptr, &off_a1, 1);
  ENUMS_EQUAL_INT(acs::CommandStatus::Ok, out.responses[0].status);
  UNSIGNED_LONGS_EQUAL(0, out.command.on_ticks[a1]);
  UNSIGNED_LONGS_EQUAL(rcs::kTicksPerPeriod, out.command.on_ticks[c2]);
  dap.reset();
  configureOnSteps(dap);
  CHECK(dap.step(&s0, &target).command.on_ticks[a1] > 0);
}

// Out of range is BAD_ARGUMENT; the ideal vehicle, which has no jets, refuses it.
TEST(CsmDap, SetJetEnableRangesAndVehicle) {
  CsmDapComponent dap;
  configureOnSteps(dap);
  std::uint32_t seq = 1;
  for (double bad : {-1.0, 65536.0, 1.5, kNaN}) {
    const acs::CommandIn c = setJetEnable(seq++, bad);
    const auto out = dap.step(nullptr, nullptr, &c, 1);
    ENUMS_EQUAL_INT(acs::CommandStatus::BadArgument, out.responses[0].status);
  }
  acs::AttitudeControlComponent ideal;
  CHECK(ideal.configure(csmConfig()) == Status::Ok);
  const acs::CommandIn c = setJetEnable(1, 0.0);
  ENUMS_EQUAL_INT(acs::CommandStatus::Refused,
                  ideal.step(nullptr, nullptr, &c, 1).responses[0].status);
}

// The component keeps the law's part of a configuration, the vehicle its own: the csm gives
// its platform back, the ideal vehicle keeps nothing of the CSM.
TEST(CsmDap, EachVehicleKeepsItsOwnConfiguration) {
  const ComponentConfig c = csmConfig(platform());
  CsmDapComponent dap;
  CHECK(dap.configure(c) == Status::Ok);
  CHECK(dap.config().csm.q_NP.coeffs() == platform().coeffs());
  CHECK(dap.config().controller.k_q == c.controller.k_q);
  acs::AttitudeControlComponent ideal;
  CHECK(ideal.configure(c) == Status::Ok);
  CHECK(ideal.config().csm.q_NP.coeffs() == Quat::Identity().coeffs());
  CHECK(ideal.config().reference.kind == c.reference.kind);
}
