// The wire mapping of every bus message (interfaces/ICD.md, "Fields, units, frames"): each
// field of the fsw struct lands in its own field of the generated type, holding the value bit
// for bit, and comes back from it unchanged; likewise from the wire side.
//
// Every field is set to a value no other field has, so that a mapping that swaps two fields
// (both ways: the round trip alone would not see it) or drops one is caught. The fields of
// each message are listed below twice, fsw side and wire side, in the same order: that list,
// not interfaces/src/wire.cpp, says which field maps to which. Two tripwires keep the lists
// whole: the fsw members listed must lay out to sizeof of the struct, and the wire scalars
// listed must serialize to the generated type's CDR size.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "acs/bus/run_config.hpp"
#include "acs/bus/wire.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using acs::Quat;
using acs::Vec3;
namespace wire = acs::bus::wire;

std::size_t roundUp(std::size_t n, std::size_t alignment) {
  return (n + alignment - 1) / alignment * alignment;
}

//! The scalars of one message in field order (integers widened, doubles as their IEEE bits)
//! with their names, and the layout figures of the tripwires.
struct Fields {
  std::vector<std::uint64_t> bits;
  std::vector<std::string> names;
  std::size_t cdr_bytes = 0;     //!< CDR: each scalar aligned to its own size (at most 8)
  std::size_t struct_bytes = 0;  //!< C++: the members listed, each at its alignment
  std::size_t struct_align = 1;

  template <typename T>
  void scalar(const std::string& name, T value) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "a scalar");
    std::uint64_t b = 0;
    if constexpr (std::is_floating_point_v<T>) {
      static_assert(sizeof(T) == sizeof(b), "double");
      std::memcpy(&b, &value, sizeof(b));
    } else {
      b = static_cast<std::uint64_t>(value);
    }
    bits.push_back(b);
    names.push_back(name);
    cdr_bytes = roundUp(cdr_bytes, sizeof(T)) + sizeof(T);
  }
  void scalar(const std::string& name, const Vec3& v) {
    scalar(name + ".x", v.x());
    scalar(name + ".y", v.y());
    scalar(name + ".z", v.z());
  }
  void scalar(const std::string& name, const Quat& q) {
    scalar(name + ".w", q.w());
    scalar(name + ".x", q.x());
    scalar(name + ".y", q.y());
    scalar(name + ".z", q.z());
  }
  void scalar(const std::string& name, const wire::Vector3& v) {
    scalar(name + ".x", v.x());
    scalar(name + ".y", v.y());
    scalar(name + ".z", v.z());
  }
  void scalar(const std::string& name, const wire::Quaternion& q) {
    scalar(name + ".w", q.w());
    scalar(name + ".x", q.x());
    scalar(name + ".y", q.y());
    scalar(name + ".z", q.z());
  }

  template <typename T, std::size_t N>
  void scalar(const std::string& name, const std::array<T, N>& a) {
    for (std::size_t i = 0; i < N; ++i) {
      scalar(name + "[" + std::to_string(i) + "]", a[i]);
    }
  }

  //! One member of the fsw struct: its scalars and its place in the struct's layout.
  template <typename T>
  void member(const std::string& name, const T& value) {
    struct_bytes = roundUp(struct_bytes, alignof(T)) + sizeof(T);
    struct_align = alignof(T) > struct_align ? alignof(T) : struct_align;
    scalar(name, value);
  }
  std::size_t structSize() const { return roundUp(struct_bytes, struct_align); }
};

// ---- the fields of each message, fsw side and wire side ---------------------------------

Fields fields(const acs::StateIn& s) {
  Fields f;
  f.member("run", s.run);
  f.member("step", s.step);
  f.member("t_s", s.t_s);
  f.member("q_NB", s.q_NB);
  f.member("omega_BN_B", s.omega_BN_B);
  return f;
}
Fields fields(const wire::AttitudeState& w) {
  Fields f;
  f.scalar("run", w.run());
  f.scalar("step", w.step());
  f.scalar("t_s", w.t_s());
  f.scalar("q_NB", w.q_NB());
  f.scalar("omega_BN_B", w.omega_BN_B());
  return f;
}

Fields fields(const acs::TorqueOut& t) {
  Fields f;
  f.member("run", t.run);
  f.member("step", t.step);
  f.member("torque_B", t.torque_B);
  return f;
}
Fields fields(const wire::TorqueCommand& w) {
  Fields f;
  f.scalar("run", w.run());
  f.scalar("step", w.step());
  f.scalar("torque_B", w.torque_B());
  f.scalar("config_digest", w.config_digest());
  return f;
}

Fields fields(const acs::ImuSample& s) {
  Fields f;
  f.member("run", s.run);
  f.member("step", s.step);
  f.member("t_s", s.t_s);
  f.member("oga_cnt", s.oga_cnt);
  f.member("iga_cnt", s.iga_cnt);
  f.member("mga_cnt", s.mga_cnt);
  f.member("valid", s.valid);
  return f;
}
Fields fields(const wire::ImuCounts& w) {
  Fields f;
  f.scalar("run", w.run());
  f.scalar("step", w.step());
  f.scalar("t_s", w.t_s());
  f.scalar("oga_cnt", w.oga_cnt());
  f.scalar("iga_cnt", w.iga_cnt());
  f.scalar("mga_cnt", w.mga_cnt());
  f.scalar("valid", w.valid());
  return f;
}

Fields fields(const acs::JetCommand& j) {
  Fields f;
  f.member("run", j.run);
  f.member("step", j.step);
  f.member("on_ticks", j.on_ticks);
  return f;
}
Fields fields(const wire::JetOnTimes& w) {
  Fields f;
  f.scalar("run", w.run());
  f.scalar("step", w.step());
  f.scalar("on_ticks", w.on_ticks());
  f.scalar("config_digest", w.config_digest());
  return f;
}

Fields fields(const acs::TargetIn& t) {
  Fields f;
  f.member("seq", t.seq);
  f.member("q_ND", t.q_ND);
  f.member("omega_DN_D", t.omega_DN_D);
  f.member("omega_dot_DN_D", t.omega_dot_DN_D);
  return f;
}
Fields fields(const wire::AttitudeTarget& w) {
  Fields f;
  f.scalar("seq", w.seq());
  f.scalar("q_ND", w.q_ND());
  f.scalar("omega_DN_D", w.omega_DN_D());
  f.scalar("omega_dot_DN_D", w.omega_dot_DN_D());
  return f;
}

Fields fields(const acs::Telemetry& t) {
  Fields f;
  f.member("run", t.run);
  f.member("step", t.step);
  f.member("mode", t.mode);
  f.member("faults", t.faults);
  f.member("attitude_error", t.attitude_error);
  f.member("rate_error", t.rate_error);
  f.member("error_angle", t.error_angle);
  f.member("torque_B", t.torque_B);
  f.member("rejected_states", t.rejected_states);
  f.member("rejected_targets", t.rejected_targets);
  f.member("stale_steps", t.stale_steps);
  f.member("omega_est_B", t.omega_est_B);
  f.member("jets_on", t.jets_on);
  f.member("jet_firings", t.jet_firings);
  f.member("commands_accepted", t.commands_accepted);
  f.member("commands_rejected", t.commands_rejected);
  f.member("law_valid", t.law_valid);
  return f;
}
Fields fields(const wire::AcsTelemetry& w) {
  Fields f;
  f.scalar("run", w.run());
  f.scalar("step", w.step());
  f.scalar("mode", w.mode());
  f.scalar("faults", w.faults());
  f.scalar("attitude_error", w.attitude_error());
  f.scalar("rate_error", w.rate_error());
  f.scalar("error_angle", w.error_angle());
  f.scalar("torque_B", w.torque_B());
  f.scalar("rejected_states", w.rejected_states());
  f.scalar("rejected_targets", w.rejected_targets());
  f.scalar("stale_steps", w.stale_steps());
  f.scalar("omega_est_B", w.omega_est_B());
  f.scalar("jets_on", w.jets_on());
  f.scalar("jet_firings", w.jet_firings());
  f.scalar("commands_accepted", w.commands_accepted());
  f.scalar("commands_rejected", w.commands_rejected());
  f.scalar("law_valid", w.law_valid());
  return f;
}

// ---- distinct values -------------------------------------------------------------------

//! The k-th double: a mantissa no other k has, both signs, magnitudes near 2^±800, and a few
//! values a careless copy changes (negative zero, subnormals, a NaN with a payload).
double value(int k) {
  switch (k % 8) {
    case 3:
      return -0.0 - std::numeric_limits<double>::denorm_min() * (k + 1);  // subnormal
    case 5:
      return std::ldexp(1.0 + 1.0 / (k + 2), 900 - 13 * k);  // large
    case 7:
      return std::ldexp(-1.0 - 1.0 / (k + 2), -900 + 11 * k);  // tiny
    default:
      break;
  }
  if (k == 2) {
    return -0.0;
  }
  if (k == 6) {
    return std::nan("0x5a5a5");  // a quiet NaN with a payload
  }
  return (k % 2 == 0 ? 1.0 : -1.0) * (k + 1.0 / (k + 3));
}
std::uint32_t value32(int k) { return 0x9E3779B9U * static_cast<std::uint32_t>(k + 1); }

acs::StateIn distinctState() {
  acs::StateIn s;
  s.run = value32(1);
  s.step = 0x0123456789ABCDEFULL;  // beyond 32 bits
  s.t_s = value(0);
  s.q_NB = Quat(value(1), value(2), value(3), value(4));  // (w, x, y, z), not normalized
  s.omega_BN_B = Vec3(value(5), value(6), value(7));
  return s;
}

acs::TorqueOut distinctTorque() {
  acs::TorqueOut t;
  t.run = value32(2);
  t.step = 0xFEDCBA9876543210ULL;
  t.torque_B = Vec3(value(8), value(9), value(10));
  return t;
}

//! Counts of both signs and the CDU's extremes, and valid set (a dropped flag reads false).
acs::ImuSample distinctImu() {
  acs::ImuSample s;
  s.run = value32(11);
  s.step = 0x0F1E2D3C4B5A6978ULL;
  s.t_s = value(34);
  s.oga_cnt = -16384;
  s.iga_cnt = 16383;
  s.mga_cnt = -4097;
  s.valid = true;
  return s;
}

//! On-times wider than a byte, each its own, so that a narrowed or shuffled jet is caught.
acs::JetCommand distinctJets() {
  acs::JetCommand j;
  j.run = value32(12);
  j.step = 0x8877665544332211ULL;
  for (std::size_t i = 0; i < j.on_ticks.size(); ++i) {
    j.on_ticks[i] = static_cast<std::uint16_t>(0x9E37U * (i + 1));  // odd factor: distinct
  }
  return j;
}

acs::TargetIn distinctTarget() {
  acs::TargetIn t;
  t.seq = value32(3);
  t.q_ND = Quat(value(11), value(12), value(13), value(14));
  t.omega_DN_D = Vec3(value(15), value(16), value(17));
  t.omega_dot_DN_D = Vec3(value(18), value(19), value(20));
  return t;
}

acs::Telemetry distinctTelemetry() {
  acs::Telemetry t;
  t.run = value32(4);
  t.step = 0x1122334455667788ULL;
  t.mode = acs::Mode::Safe;
  t.faults = acs::fault::kStateRejected | acs::fault::kGimbalAlarm | acs::fault::kCycleSlip;
  t.attitude_error = Vec3(value(21), value(22), value(23));
  t.rate_error = Vec3(value(24), value(25), value(26));
  t.error_angle = value(27);
  t.torque_B = Vec3(value(28), value(29), value(30));
  t.rejected_states = value32(5);
  t.rejected_targets = value32(6);
  t.stale_steps = value32(7);
  t.omega_est_B = Vec3(value(31), value(32), value(33));
  t.jets_on = 0xA5C3U;
  t.jet_firings = value32(8);
  t.commands_accepted = value32(9);
  t.commands_rejected = value32(10);
  t.law_valid = 0x5AU;  // not a flag value: a byte no other field holds
  return t;
}

// ---- checks ----------------------------------------------------------------------------

//! Every scalar of EXPECTED and ACTUAL bit for bit, named by field.
void checkSame(const Fields& expected, const Fields& actual, const char* what) {
  CHECK_EQUAL_TEXT(expected.bits.size(), actual.bits.size(), what);
  for (std::size_t i = 0; i < expected.bits.size(); ++i) {
    const std::string text = std::string(what) + ": " + expected.names[i];
    UNSIGNED_LONGLONGS_EQUAL_TEXT(expected.bits[i], actual.bits[i], text.c_str());
  }
}

//! No two scalars share a value, else a swap of those two would go unseen.
void checkDistinct(const Fields& f) {
  for (std::size_t i = 0; i < f.bits.size(); ++i) {
    for (std::size_t j = i + 1; j < f.bits.size(); ++j) {
      const std::string text = f.names[i] + " and " + f.names[j] + " share a value";
      CHECK_TEXT(f.bits[i] != f.bits[j], text.c_str());
    }
  }
}

//! The FSW's answers carry the digest of the configuration flown, a wire field beside the
//! fsw struct's: a value no other field has.
constexpr std::uint64_t kDigest = 0x0123456789abcdefULL;

//! The wire sample of an fsw struct, and what it must hold: the struct's fields, and for an
//! answer (torque, jets) the digest after them.
template <typename Fsw>
auto stampedWire(const Fsw& fsw, Fields& expected) {
  if constexpr (std::is_same_v<Fsw, acs::TorqueOut> || std::is_same_v<Fsw, acs::JetCommand>) {
    expected.scalar("config_digest", kDigest);
    return acs::bus::toWire(fsw, kDigest);
  } else {
    return acs::bus::toWire(fsw);
  }
}

//! The whole contract for one message: FSW is a struct with every field distinct, SCALARS
//! the number of its scalars (counted by hand from the struct).
template <typename Fsw>
void checkMapping(const Fsw& fsw, std::size_t scalars) {
  const Fields original = fields(fsw);
  CHECK_EQUAL(scalars, original.bits.size());
  checkDistinct(original);
  // Tripwire: a member added to the struct and missing from the list above.
  CHECK_EQUAL_TEXT(sizeof(Fsw), original.structSize(), "a member is missing from fields()");

  // toWire puts each value in its own wire field; the wire sample so made has every field
  // distinct, and fromWire takes each back to its own fsw field.
  Fields expected = original;
  const auto w = stampedWire(fsw, expected);
  checkDistinct(expected);
  const Fields on_wire = fields(w);
  checkSame(expected, on_wire, "fsw -> wire, field by field");
  // Tripwire: a field of the IDL type missing from the wire list.
  CHECK_EQUAL_TEXT(std::remove_const_t<decltype(w)>::getCdrSerializedSize(w), on_wire.cdr_bytes,
                   "an IDL field is missing from fields()");
  checkSame(original, fields(acs::bus::fromWire(w)), "fsw -> wire -> fsw");
}

}  // namespace

TEST_GROUP(WireMapping){};

TEST(WireMapping, State) { checkMapping(distinctState(), 1 + 1 + 1 + 4 + 3); }

TEST(WireMapping, Torque) { checkMapping(distinctTorque(), 1 + 1 + 3); }

TEST(WireMapping, Imu) { checkMapping(distinctImu(), 1 + 1 + 1 + 1 + 1 + 1 + 1); }

TEST(WireMapping, Jets) { checkMapping(distinctJets(), 1 + 1 + acs::rcs::kJets); }

TEST(WireMapping, Target) { checkMapping(distinctTarget(), 1 + 4 + 3 + 3); }

TEST(WireMapping, Telemetry) {
  checkMapping(distinctTelemetry(),
               1 + 1 + 1 + 1 + 3 + 3 + 1 + 3 + 1 + 1 + 1 + 3 + 1 + 1 + 1 + 1 + 1);
}

//! The value generator's specials are what they claim, so that they test what they should.
TEST(WireMapping, DistinctValuesIncludeTheHardCases) {
  CHECK(std::signbit(value(2)) && value(2) == 0.0);
  CHECK(std::fpclassify(value(3)) == FP_SUBNORMAL);
  CHECK(std::isnan(value(6)));
  CHECK(std::fabs(value(5)) > 1e200);
  CHECK(std::fabs(value(7)) < 1e-200 && std::fpclassify(value(7)) == FP_NORMAL);
}

TEST_GROUP(RunConfigDigest){};

//! The study's default run (manifold, FL on, simplified inertia, scalar gains 5e4 / 1e5, step
//! reference, 50 Hz, steps 0 … 1000, no script): its digest as computed apart, with Python's
//! struct.pack('<…') of the canonical encoding of ICD.md ("Run configuration: the digest", 125
//! bytes) and FNV-1a 64 written out there.
acs::bus::RunConfig studyRun() {
  acs::bus::RunConfig c;
  c.run = 7;
  c.rate_hz = 50.0;
  c.last_step = 1000;
  c.script_digest = acs::bus::Fnv1a64().value();  // the empty script
  return c;
}

TEST(RunConfigDigest, IsTheCanonicalEncodingsFnv1a64) {
  UNSIGNED_LONGLONGS_EQUAL(0x7160728bc5744e7cULL, acs::bus::digestOf(studyRun()));
}

TEST(RunConfigDigest, NamesTheConfigurationNotTheRun) {
  const acs::bus::RunConfig c = studyRun();
  acs::bus::RunConfig other_run = c;
  other_run.run = 8;
  UNSIGNED_LONGLONGS_EQUAL(acs::bus::digestOf(c), acs::bus::digestOf(other_run));
  acs::bus::RunConfig euler = c;
  euler.component.controller.error = acs::ErrorKind::Euler;
  CHECK(acs::bus::digestOf(euler) != acs::bus::digestOf(c));
  acs::bus::RunConfig realigned = c;
  realigned.component.csm.q_NP = acs::Quat(std::cos(0.1), 0.0, 0.0, std::sin(0.1));
  CHECK(acs::bus::digestOf(realigned) != acs::bus::digestOf(c));
}

TEST(RunConfigDigest, CrossesTheWireUnchanged) {
  acs::bus::RunConfig c = studyRun();
  c.vehicle = acs::bus::VehicleKind::Csm;
  c.rate_hz = 10.0;
  c.component.controller.torque_limited = true;
  c.component.controller.torque_limit_B = Vec3(1.0, 2.0, 3.0);
  c.component.reference.kind = acs::ReferenceKind::Slew;
  c.component.reference.profile = acs::SlewProfile::Trapezoid;
  const acs::bus::RunConfig back = acs::bus::fromWire(acs::bus::toWire(c));
  UNSIGNED_LONGLONGS_EQUAL(acs::bus::digestOf(c), acs::bus::digestOf(back));
  UNSIGNED_LONGS_EQUAL(c.run, back.run);
  STRCMP_EQUAL("", acs::bus::refusalOf(acs::bus::toWire(c), acs::bus::VehicleKind::Csm).c_str());
  STRCMP_EQUAL("the run is for the csm vehicle; this FSW flies the ideal",
               acs::bus::refusalOf(acs::bus::toWire(c), acs::bus::VehicleKind::Ideal).c_str());
}
