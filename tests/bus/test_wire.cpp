// The wire mapping of every bus message (interfaces/ICD.md, "Fields, units, frames"): each
// field of the fsw struct lands in its own field of the generated type, holding the value bit
// for bit, and comes back from it unchanged; likewise from the wire side.
//
// Every field is set to a value no other field has, so that a mapping that swaps two fields
// (both ways: the round trip alone would not see it) or drops one is caught. The fields are
// the declaration's rows (acs/message_table.hpp), read here by name on both sides. Two
// tripwires keep the reading whole: the fsw members read must lay out to sizeof of the
// struct, and the wire scalars read must serialize to the generated type's CDR size.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "acs/bus/run_config.hpp"
#include "acs/bus/run_config_table.hpp"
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
  std::vector<bool> flags;       //!< a boolean: two of them cannot be told apart by value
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
    flags.push_back(std::is_same_v<T, bool>);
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

// ---- the fields of each message, fsw side and wire side, by the declared rows ------------

#define ACS_TEST_MEMBER(field, ...) f.member(#field, m.field);
#define ACS_TEST_SCALAR(field, ...) f.scalar(#field, w.field());
#define ACS_TEST_FIELDS(fsw, idl, rows, about)           \
  Fields fields(const acs::fsw& m) {                     \
    Fields f;                                            \
    rows(ACS_TEST_MEMBER, ACS_DICTIONARY_SKIP) return f; \
  }                                                      \
  Fields fields(const wire::idl& w) {                    \
    Fields f;                                            \
    rows(ACS_TEST_SCALAR, ACS_TEST_SCALAR) return f;     \
  }
ACS_MESSAGES(ACS_TEST_FIELDS)
#undef ACS_TEST_FIELDS
#undef ACS_TEST_SCALAR
#undef ACS_TEST_MEMBER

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

//! Sets each scalar of a message to the next value of its kind: doubles value(k), integers
//! value32(k) or a 64-bit or narrow spread of k, enums an octet no enumerator has (it must
//! still cross unchanged), booleans as below (the first one true: a dropped flag reads false).
class Distinct {
 public:
  explicit Distinct(int pass = 0) : pass_(pass) {}
  void set(double& x) { x = value(k_++); }
  void set(std::uint64_t& x) { x = 0x0123456789ABCDEFULL + 0x9E3779B97F4A7C15ULL * k_++; }
  void set(std::uint32_t& x) { x = value32(k_++); }
  void set(std::int32_t& x) { x = -16384 + 4099 * (k_++ % 8); }  // the CDU's range, both signs
  void set(std::uint16_t& x) { x = static_cast<std::uint16_t>(0x9E37U * (k_++ + 1)); }
  void set(std::uint8_t& x) { x = static_cast<std::uint8_t>(0xA0 + k_++); }
  //! Booleans numbered from 1: in pass p each is bit p of its number, so that two passes
  //! tell any two of three apart.
  void set(bool& x) { x = ((++flags_ >> pass_) & 1) != 0; }
  template <typename E, typename = std::enable_if_t<std::is_enum_v<E>>>
  void set(E& x) {
    x = static_cast<E>(0x80 + k_++);
  }
  void set(Vec3& v) {
    for (int i = 0; i < 3; ++i) {
      set(v[i]);
    }
  }
  void set(Quat& q) {
    set(q.w());
    set(q.x());
    set(q.y());
    set(q.z());
  }
  template <typename T, std::size_t N>
  void set(std::array<T, N>& a) {
    for (T& x : a) {
      set(x);
    }
  }

 private:
  int k_ = 0;
  int flags_ = 0;
  int pass_;
};

//! The message with every field distinct, field by field in the declaration's order.
template <typename Fsw>
Fsw distinct();
#define ACS_TEST_SET(field, ...) d.set(m.field);
#define ACS_TEST_DISTINCT(fsw, idl, rows, about)      \
  template <>                                         \
  acs::fsw distinct() {                               \
    acs::fsw m;                                       \
    Distinct d;                                       \
    rows(ACS_TEST_SET, ACS_DICTIONARY_SKIP) return m; \
  }
ACS_MESSAGES(ACS_TEST_DISTINCT)
#undef ACS_TEST_DISTINCT
#undef ACS_TEST_SET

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
      CHECK_TEXT((f.flags[i] && f.flags[j]) || f.bits[i] != f.bits[j], text.c_str());
    }
  }
}

//! The FSW's answers carry the digest of the configuration flown, a wire field beside the
//! fsw struct's: a value no other field has.
constexpr std::uint64_t kDigest = 0x0123456789abcdefULL;

//! The wire-only fields of a message (the declaration's W rows): the digest the bus stamps.
template <typename Fsw>
Fields stampOf();
#define ACS_TEST_STAMP(field, ...) f.scalar(#field, kDigest);
#define ACS_TEST_STAMPS(fsw, idl, rows, about)          \
  template <>                                           \
  Fields stampOf<acs::fsw>() {                          \
    Fields f;                                           \
    rows(ACS_DICTIONARY_SKIP, ACS_TEST_STAMP) return f; \
  }
ACS_MESSAGES(ACS_TEST_STAMPS)
#undef ACS_TEST_STAMPS
#undef ACS_TEST_STAMP

//! Whether the bus's toWire of the message takes the digest (an answer: torque, jets).
template <typename Fsw, typename = void>
struct Stamped : std::false_type {};
template <typename Fsw>
struct Stamped<Fsw,
               std::void_t<decltype(acs::bus::toWire(std::declval<const Fsw&>(), std::uint64_t{}))>>
    : std::true_type {};

//! The wire sample of an fsw struct, and what it must hold: the struct's fields, then the
//! wire-only ones (the digest of an answer).
template <typename Fsw>
auto stampedWire(const Fsw& fsw, Fields& expected) {
  const Fields stamp = stampOf<Fsw>();
  expected.bits.insert(expected.bits.end(), stamp.bits.begin(), stamp.bits.end());
  expected.names.insert(expected.names.end(), stamp.names.begin(), stamp.names.end());
  CHECK_EQUAL_TEXT(Stamped<Fsw>::value, !stamp.bits.empty(), "a digest without its W row");
  if constexpr (Stamped<Fsw>::value) {
    return acs::bus::toWire(fsw, kDigest);
  } else {
    return acs::bus::toWire(fsw);
  }
}

//! The whole contract for one message: FSW is a struct with every field distinct.
template <typename Fsw>
void checkMapping(const Fsw& fsw) {
  const Fields original = fields(fsw);
  CHECK(!original.bits.empty());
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

// One test per declared message.
#define ACS_TEST_MESSAGE(fsw, idl, rows, about) \
  TEST(WireMapping, fsw) { checkMapping(distinct<acs::fsw>()); }
ACS_MESSAGES(ACS_TEST_MESSAGE)
#undef ACS_TEST_MESSAGE

//! The value generator's specials are what they claim, so that they test what they should.
TEST(WireMapping, DistinctValuesIncludeTheHardCases) {
  CHECK(std::signbit(value(2)) && value(2) == 0.0);
  CHECK(std::fpclassify(value(3)) == FP_SUBNORMAL);
  CHECK(std::isnan(value(6)));
  CHECK(std::fabs(value(5)) > 1e200);
  CHECK(std::fabs(value(7)) < 1e-200 && std::fpclassify(value(7)) == FP_NORMAL);
}

//! The run configuration's wire fields, by the declared rows (acs/bus/run_config_table.hpp):
//! each names the member of bus::RunConfig it carries.
Fields fields(const acs::bus::RunConfig& m) {
  Fields f;
#define ACS_TEST_RUN_MEMBER(field, member, ...) f.scalar(#field, m.member);
  ACS_RUN_CONFIG_FIELDS(ACS_TEST_RUN_MEMBER)
#undef ACS_TEST_RUN_MEMBER
  return f;
}
Fields fields(const wire::RunConfig& w) {
  Fields f;
#define ACS_TEST_RUN_SCALAR(field, ...) f.scalar(#field, w.field());
  ACS_RUN_CONFIG_FIELDS(ACS_TEST_RUN_SCALAR)
#undef ACS_TEST_RUN_SCALAR
  return f;
}

//! Its three booleans in two passes (each pair differs in one), the rest distinct.
TEST(WireMapping, RunConfig) {
  for (int pass = 0; pass < 2; ++pass) {
    acs::bus::RunConfig c;
    Distinct d(pass);
#define ACS_TEST_RUN_SET(field, member, ...) d.set(c.member);
    ACS_RUN_CONFIG_FIELDS(ACS_TEST_RUN_SET)
#undef ACS_TEST_RUN_SET
    const Fields original = fields(c);
    checkDistinct(original);
    const wire::RunConfig w = acs::bus::toWire(c);
    const Fields on_wire = fields(w);
    checkSame(original, on_wire, "fsw -> wire, field by field");
    CHECK_EQUAL_TEXT(wire::RunConfig::getCdrSerializedSize(w), on_wire.cdr_bytes,
                     "an IDL field is missing from the rows");
    checkSame(original, fields(acs::bus::fromWire(w)), "fsw -> wire -> fsw");
  }
}

TEST_GROUP(RunConfigDigest){};

//! The study's default run (manifold, FL on, simplified inertia, scalar gains 5e4 / 1e5, step
//! reference, 50 Hz, steps 0 … 1000, no script): its digest as computed apart, with Python's
//! struct.pack('<…') of the canonical encoding of ICD.md ("Run configuration: the digest", 127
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
  UNSIGNED_LONGLONGS_EQUAL(0x53819ceb53d12fbaULL, acs::bus::digestOf(studyRun()));
}

TEST(RunConfigDigest, NamesTheConfigurationNotTheRun) {
  const acs::bus::RunConfig c = studyRun();
  acs::bus::RunConfig other_run = c;
  other_run.run = 8;
  UNSIGNED_LONGLONGS_EQUAL(acs::bus::digestOf(c), acs::bus::digestOf(other_run));
  acs::bus::RunConfig euler = c;
  euler.component.controller.error = acs::ErrorKind::Euler;
  CHECK(acs::bus::digestOf(euler) != acs::bus::digestOf(c));
  acs::bus::RunConfig every_period = c;
  every_period.component.controller.amgb_refresh = acs::AmgbRefresh::Period;
  CHECK(acs::bus::digestOf(every_period) != acs::bus::digestOf(c));
  acs::bus::RunConfig realigned = c;
  realigned.component.csm.q_NP = acs::Quat(std::cos(0.1), 0.0, 0.0, std::sin(0.1));
  CHECK(acs::bus::digestOf(realigned) != acs::bus::digestOf(c));
  acs::bus::RunConfig phase_plane = c;
  phase_plane.component.csm.jet_law = acs::JetLaw::PhasePlane;
  CHECK(acs::bus::digestOf(phase_plane) != acs::bus::digestOf(c));
}

// The jet law fires jets: an ideal FSW refuses any but the PD, a csm FSW any law it does not
// know; each says which and what is allowed.
TEST(RunConfigDigest, AJetLawIsRefusedWhereItCannotFly) {
  acs::bus::RunConfig c = studyRun();
  c.component.csm.jet_law = acs::JetLaw::PhasePlaneWide;
  STRCMP_EQUAL("jet law 2 fires jets: the ideal vehicle has none (0 pd)",
               acs::bus::refusalOf(acs::bus::toWire(c), acs::bus::VehicleKind::Ideal).c_str());
  c.vehicle = acs::bus::VehicleKind::Csm;
  c.rate_hz = 10.0;
  STRCMP_EQUAL("", acs::bus::refusalOf(acs::bus::toWire(c), acs::bus::VehicleKind::Csm).c_str());
  wire::RunConfig w = acs::bus::toWire(c);
  w.jet_law(3);
  STRCMP_EQUAL("jet law 3 is not 0 pd, 1 phase-plane or 2 phase-plane-wide",
               acs::bus::refusalOf(w, acs::bus::VehicleKind::Csm).c_str());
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

TEST(RunConfigDigest, TheGimbalErrorIsRefusedOnTheIdealVehicleAndOutOfRangeValuesEverywhere) {
  acs::bus::RunConfig c = studyRun();
  c.component.controller.error = acs::ErrorKind::Gimbal;
  STRCMP_EQUAL(
      "error kind 2 gimbal needs the csm's IMU (its gimbal angles); this FSW flies the "
      "ideal vehicle",
      acs::bus::refusalOf(acs::bus::toWire(c), acs::bus::VehicleKind::Ideal).c_str());
  c.vehicle = acs::bus::VehicleKind::Csm;
  c.rate_hz = 10.0;
  STRCMP_EQUAL("", acs::bus::refusalOf(acs::bus::toWire(c), acs::bus::VehicleKind::Csm).c_str());
  wire::RunConfig w = acs::bus::toWire(c);
  w.error(3);
  STRCMP_EQUAL("error kind 3 is not 0 euler, 1 manifold or 2 gimbal",
               acs::bus::refusalOf(w, acs::bus::VehicleKind::Csm).c_str());
  w = acs::bus::toWire(c);
  w.amgb_refresh(2);
  STRCMP_EQUAL("AMGB refresh 2 is not 0 once a second or 1 every period",
               acs::bus::refusalOf(w, acs::bus::VehicleKind::Csm).c_str());
}
