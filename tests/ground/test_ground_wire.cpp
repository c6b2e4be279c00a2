// The console's bus mapping of commands, responses and events, bit for bit through the real
// CDR encoding: the one part of the ground's tests that needs Fast DDS.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>

#include "acs/bus/wire.hpp"
#include "acsPubSubTypes.h"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen and the STL
// clang-format on

using namespace acs;

namespace {

std::uint64_t bitsOf(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
double fromBits(std::uint64_t b) {
  double x = 0.0;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
// Doubles that a lossy mapping would change: a NaN payload, -0, a subnormal, infinity.
const double kOdd[6] = {fromBits(0x7FF8000000000ABCULL),         -0.0,      4.9e-324,
                        std::numeric_limits<double>::infinity(), 1.0 / 3.0, -1e300};

//! The wire type through the real CDR encoding and back.
template <class PubSub, class Wire>
Wire cdrTrip(Wire w) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&w)());
  CHECK(type.serialize(&w, &payload));
  Wire back;
  CHECK(type.deserialize(&payload, &back));
  return back;
}

}  // namespace

TEST_GROUP(GroundWire){};

TEST(GroundWire, CommandCrossesBitForBit) {
  CommandIn c;
  c.seq = 0xDEADBEEF;
  c.opcode = 0xFFFE;
  std::copy(std::begin(kOdd), std::end(kOdd), c.args.begin());
  const CommandIn back = bus::fromWire(cdrTrip<::acs::CommandPubSubType>(bus::toWire(c)));
  UNSIGNED_LONGS_EQUAL(c.seq, back.seq);
  UNSIGNED_LONGS_EQUAL(c.opcode, back.opcode);
  for (int i = 0; i < kCommandArgs; ++i) {
    UNSIGNED_LONGLONGS_EQUAL(bitsOf(kOdd[i]), bitsOf(back.args[static_cast<std::size_t>(i)]));
  }
}

TEST(GroundWire, ResponseCrossesWithUnknownStatusKept) {
  CommandResponse r;
  r.run = 7;
  r.step = 0x1234567890ULL;
  r.seq = 99;
  r.opcode = 3;
  r.status = static_cast<CommandStatus>(9);  // not in the ICD: the ground must still see it
  r.argument = 1;
  const CommandResponse back =
      bus::fromWire(cdrTrip<::acs::AcsCommandResponsePubSubType>(bus::toWire(r)));
  UNSIGNED_LONGS_EQUAL(7, back.run);
  UNSIGNED_LONGLONGS_EQUAL(0x1234567890ULL, back.step);
  UNSIGNED_LONGS_EQUAL(99, back.seq);
  UNSIGNED_LONGS_EQUAL(3, back.opcode);
  UNSIGNED_LONGS_EQUAL(9, static_cast<unsigned>(back.status));
  UNSIGNED_LONGS_EQUAL(1, back.argument);
}

TEST(GroundWire, EventCrossesBitForBit) {
  EventRecord e;
  e.run = 5;
  e.step = 77;
  e.id = 0xABCD;
  e.severity = Severity::WarningHi;
  std::copy(kOdd, kOdd + kEventValues, e.values.begin());
  const EventRecord back = bus::fromWire(cdrTrip<::acs::EventPubSubType>(bus::toWire(e)));
  UNSIGNED_LONGS_EQUAL(5, back.run);
  UNSIGNED_LONGLONGS_EQUAL(77, back.step);
  UNSIGNED_LONGS_EQUAL(0xABCD, back.id);
  UNSIGNED_LONGS_EQUAL(4, static_cast<unsigned>(back.severity));
  for (int i = 0; i < kEventValues; ++i) {
    UNSIGNED_LONGLONGS_EQUAL(bitsOf(kOdd[i]), bitsOf(back.values[static_cast<std::size_t>(i)]));
  }
}
