#include "acs/link/payloads.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <type_traits>

#include "acs/dictionary_table.hpp"
#include "acs/message_table.hpp"

namespace acs::link {

void Writer::le(std::uint64_t value, std::size_t bytes) {
  if (!ok_ || capacity_ - size_ < bytes) {
    ok_ = false;
    return;
  }
  for (std::size_t i = 0; i < bytes; ++i) {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-bounds-pointer-arithmetic): capacity_ checked above
    buffer_[size_++] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

void Writer::f64(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  u64(bits);
}

void Writer::vec3(const Vec3& v) {
  for (int i = 0; i < 3; ++i) {
    f64(v[i]);
  }
}

void Writer::quat(const Quat& q) {
  f64(q.w());
  f64(q.x());
  f64(q.y());
  f64(q.z());
}

std::uint64_t Reader::le(std::size_t bytes) {
  if (!ok_ || size_ - read_ < bytes) {
    ok_ = false;
    return 0;
  }
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < bytes; ++i) {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-bounds-pointer-arithmetic): within size_, checked above
    value |= static_cast<std::uint64_t>(data_[read_++]) << (8 * i);
  }
  return value;
}

void Reader::f64(double& v) {
  const std::uint64_t bits = le(8);
  std::memcpy(&v, &bits, sizeof v);
}

void Reader::vec3(Vec3& v) {
  for (int i = 0; i < 3; ++i) {
    f64(v[i]);
  }
}

void Reader::quat(Quat& q) {
  double w = 0.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  f64(w);
  f64(x);
  f64(y);
  f64(z);
  q = Quat(w, x, y, z);
}

void Reader::flag(bool& v) {
  const std::uint64_t raw = le(1);
  ok_ = ok_ && raw <= 1;
  v = raw == 1;
}

void Reader::count(std::size_t& n, std::size_t max) {
  n = static_cast<std::size_t>(le(1));
  ok_ = ok_ && n <= max;
  n = ok_ ? n : 0;
}

namespace {

//! The largest enumerator of Enum among the dictionary's value rows, and how many rows it has.
struct LastValue {
  std::uint8_t value = 0;
  int rows = 0;
};

template <class Enum, class Value>
constexpr void keepLargest(LastValue& last, Value value) {
  if constexpr (std::is_same_v<Enum, Value>) {
    last.value = std::max(last.value, static_cast<std::uint8_t>(value));
    ++last.rows;
  }
}

// The last enumerator of each enumeration a message carries (a larger octet is refused), from
// the rows that name its values.
template <class Enum>
constexpr LastValue lastValueOf() {
  LastValue last;
#define ACS_LINK_KEEP_LARGEST(enumeration, value, name, meaning) keepLargest<Enum>(last, value);
  ACS_DICTIONARY_VALUES(ACS_LINK_KEEP_LARGEST)
#undef ACS_LINK_KEEP_LARGEST
  return last;
}

template <class Enum>
constexpr Enum lastOf() {
  static_assert(lastValueOf<Enum>().rows > 0, "an enumeration with value rows in the dictionary");
  return static_cast<Enum>(lastValueOf<Enum>().value);
}

//! One field, encoded by its C++ type: integers little-endian, doubles as their bits, enums
//! and booleans as one checked octet, arrays element by element.
template <class Io, class T>
void field(Io& io, T& v) {
  if constexpr (detail::IsArray<T>::value) {
    for (auto& element : v) {
      field(io, element);
    }
  } else if constexpr (std::is_enum_v<T>) {
    io.enumeration(v, lastOf<T>());
  } else if constexpr (std::is_same_v<T, bool>) {
    io.flag(v);
  } else if constexpr (std::is_same_v<T, double>) {
    io.f64(v);
  } else if constexpr (std::is_same_v<T, Vec3>) {
    io.vec3(v);
  } else if constexpr (std::is_same_v<T, Quat>) {
    io.quat(v);
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    io.i32(v);
  } else {
    static_assert(std::is_unsigned_v<T>, "a field type of acs/message_table.hpp");
    if constexpr (sizeof(T) == 1) {
      io.u8(v);
    } else if constexpr (sizeof(T) == 2) {
      io.u16(v);
    } else if constexpr (sizeof(T) == 4) {
      io.u32(v);
    } else {
      io.u64(v);
    }
  }
}

}  // namespace

// Each message's payload: its declared fields in wire order (acs/message_table.hpp).
#define ACS_LINK_FIELD(name, ...) field(io, m.name);
// NOLINTBEGIN(bugprone-macro-parentheses): a type name in a declaration, by design
#define ACS_LINK_MESSAGE(fsw, idl, rows, about) \
  template <class Io>                           \
  void fields(Io& io, fsw& m) {                 \
    rows(ACS_LINK_FIELD, ACS_DICTIONARY_SKIP)   \
  }
// NOLINTEND(bugprone-macro-parentheses)
ACS_MESSAGES(ACS_LINK_MESSAGE)
#undef ACS_LINK_MESSAGE
#undef ACS_LINK_FIELD

template <class Io>
void fields(Io& io, ComponentConfig& m) {
  ControllerConfig& c = m.controller;
  io.enumeration(c.error, ErrorKind::Gimbal);
  io.enumeration(c.amgb_refresh, AmgbRefresh::Period);
  io.flag(c.feedback_linearization);
  io.enumeration(c.design_inertia, DesignInertia::Full);
  io.enumeration(c.gains, GainShape::Inertia);
  io.f64(c.k_q);
  io.f64(c.k_w);
  io.flag(c.torque_limited);
  io.vec3(c.torque_limit_B);
  ReferenceConfig& ref = m.reference;
  io.enumeration(ref.kind, ReferenceKind::Slew);
  io.f64(ref.slew_rate_max);
  io.f64(ref.slew_accel_max);
  io.enumeration(ref.profile, SlewProfile::Trapezoid);
  io.quat(m.csm.q_NP);
  RateObserverConfig& o = m.csm.observer;
  io.enumeration(o.design_inertia, DesignInertia::Full);
  io.f64(o.omega_n);
  io.f64(o.zeta);
  io.f64(o.period_s);
  io.enumeration(m.csm.jets.roll_quads, RollQuads::BD);
  io.f64(m.csm.jets.deadband_Nm);
  io.enumeration(m.csm.jet_law, JetLaw::PhasePlaneWide);
}

template <class Io>
void fields(Io& io, ConfigureRequest& m) {
  io.enumeration(m.vehicle, Vehicle::Csm);
  fields(io, m.config);
}

template <class Io>
void fields(Io& io, ConfigureAnswer& m) {
  io.enumeration(m.status, Status::InvalidVehicle);
}

template void fields(Writer& io, StateIn& m);
template void fields(Writer& io, ImuSample& m);
template void fields(Writer& io, TargetIn& m);
template void fields(Writer& io, TorqueOut& m);
template void fields(Writer& io, JetCommand& m);
template void fields(Writer& io, CommandIn& m);
template void fields(Writer& io, CommandResponse& m);
template void fields(Writer& io, EventRecord& m);
template void fields(Writer& io, Telemetry& m);
template void fields(Writer& io, ComponentConfig& m);
template void fields(Writer& io, ConfigureRequest& m);
template void fields(Writer& io, ConfigureAnswer& m);
template void fields(Reader& io, StateIn& m);
template void fields(Reader& io, ImuSample& m);
template void fields(Reader& io, TargetIn& m);
template void fields(Reader& io, TorqueOut& m);
template void fields(Reader& io, JetCommand& m);
template void fields(Reader& io, CommandIn& m);
template void fields(Reader& io, CommandResponse& m);
template void fields(Reader& io, EventRecord& m);
template void fields(Reader& io, Telemetry& m);
template void fields(Reader& io, ComponentConfig& m);
template void fields(Reader& io, ConfigureRequest& m);
template void fields(Reader& io, ConfigureAnswer& m);

}  // namespace acs::link
