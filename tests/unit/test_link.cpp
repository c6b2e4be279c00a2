// The serial link's codec: CRC-32 and COBS against their published vectors and an independent
// CRC (Boost's), frames and payloads round trip bit for bit, and a flipped bit, a dropped, a
// repeated or an out-of-order frame is detected and counted, never taken as valid.
#include <algorithm>
#include <boost/crc.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "acs/link/frame.hpp"
#include "acs/link/payloads.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using namespace acs;
using namespace acs::link;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes cobs(const Bytes& in) {
  Bytes out(cobsBound(in.size()));
  out.resize(cobsEncode(in.data(), in.size(), out.data(), out.size()));
  return out;
}

Bytes range(int first, int last) {  // first … last inclusive
  Bytes b;
  for (int v = first; v <= last; ++v) {
    b.push_back(static_cast<std::uint8_t>(v));
  }
  return b;
}

Bytes concat(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Bytes frameOf(MessageType type, std::uint32_t seq, const Bytes& payload) {
  Bytes out(kMaxEncoded);
  out.resize(encodeFrame(type, seq, payload.data(), payload.size(), out.data(), out.size()));
  return out;
}

// A reader over a buffer of its own, as the image and the agent own theirs.
struct OwnedReader {
  explicit OwnedReader(std::size_t capacity = kMaxEncoded) : buffer(capacity) {}
  Bytes buffer;
  FrameReader reader{buffer.data(), buffer.size()};
};

// The raw frame built field by field, as frameOf's bytes should decode: header, payload, CRC.
Bytes rawFrame(MessageType type, std::uint32_t seq, const Bytes& payload) {
  Bytes raw = {static_cast<std::uint8_t>(type),
               static_cast<std::uint8_t>(seq),
               static_cast<std::uint8_t>(seq >> 8),
               static_cast<std::uint8_t>(seq >> 16),
               static_cast<std::uint8_t>(seq >> 24),
               static_cast<std::uint8_t>(payload.size()),
               static_cast<std::uint8_t>(payload.size() >> 8)};
  raw = concat(raw, payload);
  const std::uint32_t crc = crc32(raw.data(), raw.size());
  for (int i = 0; i < 4; ++i) {
    raw.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  }
  return raw;
}

struct Fed {
  std::vector<FrameStatus> statuses;  // every non-pending status, in order
  std::vector<FrameView> frames;      // header fields of the valid ones
  std::vector<Bytes> payloads;
};

Fed feed(FrameReader& reader, const Bytes& bytes) {
  Fed fed;
  for (const std::uint8_t b : bytes) {
    const FrameStatus s = reader.push(b);
    if (s == FrameStatus::Pending) {
      continue;
    }
    fed.statuses.push_back(s);
    if (s == FrameStatus::Frame) {
      fed.frames.push_back(reader.frame());
      fed.payloads.emplace_back(reader.frame().payload,
                                reader.frame().payload + reader.frame().length);
    }
  }
  return fed;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_GROUP(Crc32){};

TEST(Crc32, CheckValueOfTheCatalogue) {
  const char* text = "123456789";
  UNSIGNED_LONGS_EQUAL(0xCBF43926UL,
                       crc32(reinterpret_cast<const std::uint8_t*>(text), std::strlen(text)));
  UNSIGNED_LONGS_EQUAL(0UL, crc32(nullptr, 0));
}

TEST(Crc32, EqualsBoostsOnRandomBytesAndContinues) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Bytes data(static_cast<std::size_t>(rng() % 600));
    for (std::uint8_t& b : data) {
      b = static_cast<std::uint8_t>(rng());
    }
    boost::crc_32_type reference;
    reference.process_bytes(data.data(), data.size());
    const std::size_t half = data.size() / 2;
    UNSIGNED_LONGS_EQUAL(reference.checksum(), crc32(data.data(), data.size()));
    UNSIGNED_LONGS_EQUAL(reference.checksum(),
                         crc32(data.data() + half, data.size() - half, crc32(data.data(), half)));
  }
}

TEST_GROUP(Cobs){};

// The examples of Cheshire and Baker's paper as the COBS literature lists them.
TEST(Cobs, PublishedExamples) {
  CHECK(cobs({0x00}) == Bytes({0x01, 0x01}));
  CHECK(cobs({0x00, 0x00}) == Bytes({0x01, 0x01, 0x01}));
  CHECK(cobs({0x00, 0x11, 0x00}) == Bytes({0x01, 0x02, 0x11, 0x01}));
  CHECK(cobs({0x11, 0x22, 0x00, 0x33}) == Bytes({0x03, 0x11, 0x22, 0x02, 0x33}));
  CHECK(cobs({0x11, 0x22, 0x33, 0x44}) == Bytes({0x05, 0x11, 0x22, 0x33, 0x44}));
  CHECK(cobs({0x11, 0x00, 0x00, 0x00}) == Bytes({0x02, 0x11, 0x01, 0x01, 0x01}));
  CHECK(cobs(range(0x01, 0xFE)) == concat({0xFF}, range(0x01, 0xFE)));
  CHECK(cobs(range(0x00, 0xFE)) == concat({0x01, 0xFF}, range(0x01, 0xFE)));
  CHECK(cobs(range(0x01, 0xFF)) == concat(concat({0xFF}, range(0x01, 0xFE)), {0x02, 0xFF}));
  CHECK(cobs(concat(range(0x02, 0xFF), {0x00})) ==
        concat(concat({0xFF}, range(0x02, 0xFF)), {0x01, 0x01}));
  CHECK(cobs(concat(range(0x03, 0xFF), {0x00, 0x01})) ==
        concat(concat({0xFE}, range(0x03, 0xFF)), {0x02, 0x01}));
}

TEST(Cobs, DecodesWhatItEncodesInPlace) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    Bytes data(static_cast<std::size_t>(rng() % 800));
    for (std::uint8_t& b : data) {
      b = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0 : rng());  // many zeros
    }
    Bytes block = cobs(data);
    CHECK(block.size() <= cobsBound(data.size()));
    for (const std::uint8_t b : block) {
      CHECK(b != 0);
    }
    const long n = cobsDecode(block.data(), block.size(), block.data());
    block.resize(static_cast<std::size_t>(n));
    CHECK(block == data);
  }
}

TEST(Cobs, MalformedBlocksAreRefused) {
  const Bytes past_end = {0x05, 0x11, 0x22};
  const Bytes zero_inside = {0x03, 0x00, 0x22};
  Bytes out(8);
  LONGS_EQUAL(-1, cobsDecode(past_end.data(), past_end.size(), out.data()));
  LONGS_EQUAL(-1, cobsDecode(zero_inside.data(), zero_inside.size(), out.data()));
  Bytes small(3);
  LONGS_EQUAL(0, cobsEncode(past_end.data(), past_end.size(), small.data(), small.size()));
}

TEST_GROUP(Frames){};

TEST(Frames, RoundTripWithHeaderFields) {
  const Bytes payload = {0x00, 0x01, 0x00, 0xFF, 0x00};
  OwnedReader owned;
  FrameReader& reader = owned.reader;
  const Fed fed = feed(reader, concat(frameOf(MessageType::Step, 0xDEADBEEF, payload),
                                      frameOf(MessageType::Hello, 3, {})));
  LONGS_EQUAL(2, fed.frames.size());
  CHECK(fed.frames[0].type == MessageType::Step);
  UNSIGNED_LONGS_EQUAL(0xDEADBEEFUL, fed.frames[0].seq);
  CHECK(fed.payloads[0] == payload);
  CHECK(fed.frames[1].type == MessageType::Hello);
  LONGS_EQUAL(0, fed.payloads[1].size());
  LONGS_EQUAL(2, reader.counters().frames);
  LONGS_EQUAL(0, reader.counters().damaged);
}

TEST(Frames, EveryFlippedBitIsDetectedAndCounted) {
  Bytes payload(300);
  for (std::size_t i = 0; i < payload.size(); ++i) {
    payload[i] = static_cast<std::uint8_t>(i * 37);
  }
  const Bytes good = frameOf(MessageType::StepAnswer, 42, payload);
  for (std::size_t bit = 0; bit < 8 * (good.size() - 1); ++bit) {  // not the delimiter
    Bytes bad = good;
    bad[bit / 8] ^= static_cast<std::uint8_t>(1U << (bit % 8));
    OwnedReader owned;
    FrameReader& reader = owned.reader;
    const Fed fed = feed(reader, bad);
    CHECK(fed.frames.empty());
    CHECK(reader.counters().damaged >= 1);
    // The reader is in step again at the next delimiter: the next frame is taken.
    const Fed after = feed(reader, good);
    LONGS_EQUAL(1, after.frames.size());
  }
}

TEST(Frames, TooLongIsOverflowAndTheNextFrameIsTaken) {
  OwnedReader owned;
  FrameReader& reader = owned.reader;
  const Fed fed = feed(reader, concat(Bytes(kMaxEncoded + 5, 0x55), {0x00}));
  LONGS_EQUAL(1, fed.statuses.size());
  CHECK(fed.statuses[0] == FrameStatus::Overflow);
  LONGS_EQUAL(1, reader.counters().damaged);
  LONGS_EQUAL(1, feed(reader, frameOf(MessageType::Nak, 1, {})).frames.size());
}

TEST(Frames, AWrongLengthFieldOrTypeIsRefused) {
  // A raw frame whose length field says 2 but carries 1 payload byte, CRC right.
  Bytes raw = {static_cast<std::uint8_t>(MessageType::Step), 1, 0, 0, 0, 2, 0, 0x7F};
  const std::uint32_t crc = crc32(raw.data(), raw.size());
  for (int i = 0; i < 4; ++i) {
    raw.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  }
  OwnedReader owned;
  FrameReader& reader = owned.reader;
  Fed fed = feed(reader, concat(cobs(raw), {0x00}));
  CHECK(fed.statuses.at(0) == FrameStatus::BadLength);
  Bytes typed = {0x63, 1, 0, 0, 0, 0, 0};
  const std::uint32_t crc2 = crc32(typed.data(), typed.size());
  for (int i = 0; i < 4; ++i) {
    typed.push_back(static_cast<std::uint8_t>(crc2 >> (8 * i)));
  }
  fed = feed(reader, concat(cobs(typed), {0x00}));
  CHECK(fed.statuses.at(0) == FrameStatus::BadType);
  LONGS_EQUAL(2, reader.counters().damaged);
  LONGS_EQUAL(0, reader.counters().frames);
}

TEST(Frames, PayloadTooLongIsNotEncoded) {
  const Bytes payload(kMaxPayload + 1, 1);
  Bytes out(kMaxEncoded + 64);
  LONGS_EQUAL(
      0, encodeFrame(MessageType::Step, 1, payload.data(), payload.size(), out.data(), out.size()));
}

// The streamed encoding is the COBS of the whole raw frame, across blocks of 254 bytes.
TEST(Frames, StreamedFrameIsTheCobsOfTheRawFrame) {
  Bytes payload(600);
  for (std::size_t i = 0; i < payload.size(); ++i) {
    payload[i] = static_cast<std::uint8_t>(i % 7 == 0 ? 0 : 1 + i % 251);
  }
  for (const std::size_t length : {std::size_t{0}, std::size_t{243}, payload.size()}) {
    const Bytes part(payload.begin(), payload.begin() + static_cast<long>(length));
    const Bytes raw = rawFrame(MessageType::StepAnswer, 0x01020304, part);
    CHECK(frameOf(MessageType::StepAnswer, 0x01020304, part) == concat(cobs(raw), {0x00}));
  }
}

// A buffer one byte short of the frame answers 0 and is not written past its capacity.
TEST(Frames, EncodingIntoTooSmallABufferAnswersZero) {
  constexpr std::uint8_t kGuard = 0xA5;
  const Bytes payload(300, 0x11);
  const std::size_t n = frameOf(MessageType::Step, 1, payload).size();
  CHECK(n > 0 && n <= frameBound(payload.size()));
  Bytes out(n + 8, kGuard);
  LONGS_EQUAL(0,
              encodeFrame(MessageType::Step, 1, payload.data(), payload.size(), out.data(), n - 1));
  CHECK(out == Bytes(out.size(), kGuard));
  LONGS_EQUAL(0, encodeFrame(MessageType::Nak, 1, nullptr, 0, out.data(),
                             frameOf(MessageType::Nak, 1, {}).size() - 1));
  CHECK(out == Bytes(out.size(), kGuard));
}

TEST(Frames, EncodingAMessageIntoTooSmallABufferAnswersZero) {
  constexpr std::uint8_t kGuard = 0xA5;
  Telemetry t{};
  Bytes scratch(kTelemetryBytes + 4, kGuard);
  Bytes frame(kMaxEncoded);
  const std::size_t n = encodeMessage(MessageType::StepAnswer, 1, t, scratch.data(), scratch.size(),
                                      frame.data(), frame.size());
  CHECK(n > 0);
  std::fill(scratch.begin(), scratch.end(), kGuard);
  Bytes out(frameBound(kTelemetryBytes) + 4, kGuard);
  // The payload scratch one byte short: nothing written past it, nothing framed.
  LONGS_EQUAL(0, encodeMessage(MessageType::StepAnswer, 1, t, scratch.data(), kTelemetryBytes - 1,
                               out.data(), out.size()));
  CHECK(Bytes(scratch.begin() + kTelemetryBytes - 1, scratch.end()) == Bytes(5, kGuard));
  CHECK(out == Bytes(out.size(), kGuard));
  // The frame one byte short: nothing is written to it.
  LONGS_EQUAL(0, encodeMessage(MessageType::StepAnswer, 1, t, scratch.data(), scratch.size(),
                               out.data(), n - 1));
  CHECK(out == Bytes(out.size(), kGuard));
  LONGS_EQUAL(n, encodeMessage(MessageType::StepAnswer, 1, t, scratch.data(), kTelemetryBytes,
                               out.data(), frameBound(kTelemetryBytes)));
}

// A reader's buffer bounds the frames it takes: a longer one is an Overflow, the next is taken.
TEST(Frames, AReaderTakesWhatItsBufferHolds) {
  const Bytes small_payload(4, 0x22);
  OwnedReader owned(frameBound(small_payload.size()));
  const Fed fed = feed(owned.reader, concat(frameOf(MessageType::Step, 1, Bytes(40, 0x33)),
                                            frameOf(MessageType::Step, 2, small_payload)));
  LONGS_EQUAL(2, fed.statuses.size());
  CHECK(fed.statuses[0] == FrameStatus::Overflow);
  CHECK(fed.statuses[1] == FrameStatus::Frame);
  CHECK(fed.payloads.at(0) == small_payload);
}

TEST_GROUP(Sequence){};

// A receiver that takes each frame whose number is the next and counts the others: frames 1
// 2 4 4 3 5 2: the 4 after 2 says 3 was dropped; the second 4 is a repeat; 3 then is older
// than the last taken (out of order); 5 is next; 2 is older.
TEST(Sequence, DroppedRepeatedAndOutOfOrderAreCountedNotTaken) {
  LinkCounters counters;
  std::uint32_t expected = 1;
  std::vector<std::uint32_t> taken;
  for (const std::uint32_t seq : {1U, 2U, 4U, 4U, 3U, 5U, 2U}) {
    const SeqVerdict v = classify(expected, seq, counters);
    if (v == SeqVerdict::Next || v == SeqVerdict::Ahead) {
      taken.push_back(seq);  // a gap is counted, and the sender's newest frame taken
      expected = seq + 1;
    }
  }
  CHECK(taken == std::vector<std::uint32_t>({1, 2, 4, 5}));
  LONGS_EQUAL(1, counters.dropped);
  LONGS_EQUAL(1, counters.repeated);
  LONGS_EQUAL(2, counters.reordered);
}

TEST(Sequence, WrapsAround) {
  LinkCounters counters;
  CHECK(classify(0, 0xFFFFFFFFU, counters) == SeqVerdict::Repeat);
  CHECK(classify(0xFFFFFFFFU, 0, counters) == SeqVerdict::Ahead);
  CHECK(classify(5, 5U + 0x80000000U, counters) == SeqVerdict::Behind);
}

TEST_GROUP(Payloads){};

namespace {
// Values that only cross bit for bit when every bit crosses: negative zero, a subnormal, a NaN
// with a payload, thirds.
const double kOdd[] = {-0.0, 4.9e-324, 1.0 / 3.0, -2.0 / 3.0, 1e300, -7.25};

template <class M>
M roundTrip(MessageType type, const M& in) {
  Bytes scratch(kMaxPayload);
  Bytes frame(kMaxEncoded);
  frame.resize(
      encodeMessage(type, 9, in, scratch.data(), scratch.size(), frame.data(), frame.size()));
  CHECK(!frame.empty());
  OwnedReader owned;
  FrameReader& reader = owned.reader;
  feed(reader, Bytes(frame.begin(), frame.end() - 1));
  CHECK(reader.push(0) == FrameStatus::Frame);
  M out{};
  CHECK(decodeMessage(reader.frame(), out));
  return out;
}
}  // namespace

TEST(Payloads, ConfigurationEveryFieldOffItsDefault) {
  ConfigureRequest in;
  in.vehicle = Vehicle::Csm;
  ControllerConfig& c = in.config.controller;
  c.error = ErrorKind::Gimbal;
  c.amgb_refresh = acs::AmgbRefresh::Period;
  c.feedback_linearization = false;
  c.design_inertia = DesignInertia::Full;
  c.gains = GainShape::Inertia;
  c.k_q = kOdd[2];
  c.k_w = kOdd[3];
  c.torque_limited = true;
  c.torque_limit_B = Vec3(1.5, kOdd[1], 3.5);
  in.config.reference = {ReferenceKind::Slew, kOdd[4], kOdd[5], SlewProfile::Trapezoid};
  in.config.csm.q_NP = Quat(0.5, -0.5, 0.5, kOdd[0]);
  in.config.csm.observer = {DesignInertia::Full, 2.5, 0.75, 0.125};
  in.config.csm.jets = {RollQuads::BD, 7.5};
  in.config.csm.jet_law = JetLaw::PhasePlaneWide;
  const ConfigureRequest out = roundTrip(MessageType::Configure, in);
  CHECK(out.vehicle == Vehicle::Csm);
  const ControllerConfig& o = out.config.controller;
  CHECK(o.error == c.error && o.amgb_refresh == c.amgb_refresh &&
        o.feedback_linearization == c.feedback_linearization &&
        o.design_inertia == c.design_inertia && o.gains == c.gains &&
        o.torque_limited == c.torque_limited);
  CHECK(sameBits(o.k_q, c.k_q) && sameBits(o.k_w, c.k_w));
  CHECK(sameBits(o.torque_limit_B.y(), kOdd[1]));
  CHECK(out.config.reference.kind == ReferenceKind::Slew);
  CHECK(out.config.reference.profile == SlewProfile::Trapezoid);
  CHECK(sameBits(out.config.reference.slew_rate_max, kOdd[4]));
  CHECK(sameBits(out.config.reference.slew_accel_max, kOdd[5]));
  CHECK(sameBits(out.config.csm.q_NP.z(), -0.0) && out.config.csm.q_NP.x() == -0.5);
  CHECK(out.config.csm.observer.design_inertia == DesignInertia::Full);
  CHECK(out.config.csm.observer.omega_n == 2.5 && out.config.csm.observer.zeta == 0.75 &&
        out.config.csm.observer.period_s == 0.125);
  CHECK(out.config.csm.jets.roll_quads == RollQuads::BD && out.config.csm.jets.deadband_Nm == 7.5);
  CHECK(out.config.csm.jet_law == JetLaw::PhasePlaneWide);
}

TEST(Payloads, StepRequestOfEachVehicle) {
  StepRequest<StateIn> ideal;
  ideal.has_sample = true;
  ideal.sample = {7, 123456789012ULL, kOdd[2], Quat(kOdd[3], 0.1, 0.2, 0.3), Vec3(kOdd[1], 2, 3)};
  ideal.has_target = true;
  ideal.target.seq = 5;
  ideal.target.omega_dot_DN_D = Vec3(kOdd[0], 0, kOdd[5]);
  ideal.command_count = 2;
  ideal.commands[1] = {77, 3, {kOdd[0], kOdd[1], kOdd[2], kOdd[3], kOdd[4], kOdd[5]}};
  const StepRequest<StateIn> i = roundTrip(MessageType::Step, ideal);
  CHECK(i.has_sample && i.has_target);
  LONGS_EQUAL(2, i.command_count);
  CHECK(i.sample.step == 123456789012ULL && sameBits(i.sample.t_s, kOdd[2]));
  CHECK(sameBits(i.sample.q_NB.w(), kOdd[3]) && sameBits(i.sample.omega_BN_B.x(), kOdd[1]));
  CHECK(sameBits(i.target.omega_dot_DN_D.x(), -0.0) && i.target.seq == 5);
  CHECK(i.commands[1].seq == 77 && i.commands[1].opcode == 3);
  for (int k = 0; k < kCommandArgs; ++k) {
    CHECK(sameBits(i.commands[1].args[static_cast<std::size_t>(k)], kOdd[k]));
  }

  StepRequest<ImuSample> csm;
  csm.has_sample = true;
  csm.sample = {3, 36011, 3601.1, -16384, 16383, -1, true};
  const StepRequest<ImuSample> c = roundTrip(MessageType::Step, csm);
  CHECK(c.has_sample && !c.has_target && c.command_count == 0);
  CHECK(c.sample.oga_cnt == -16384 && c.sample.iga_cnt == 16383 && c.sample.mga_cnt == -1);
  CHECK(c.sample.valid && c.sample.step == 36011);
}

TEST(Payloads, StepAnswerWithResponsesAndAFullEventBatch) {
  static StepAnswer<JetCommand> in;  // a full event batch: not on the test's stack
  in.out.answered = true;
  in.out.command.run = 4;
  for (std::size_t j = 0; j < in.out.command.on_ticks.size(); ++j) {
    in.out.command.on_ticks[j] = static_cast<std::uint16_t>(j == 3 ? 160 : 23 * (j % 2));
  }
  Telemetry& t = in.out.telemetry;
  t.mode = Mode::Safe;
  t.faults = 0x81;
  t.error_angle = kOdd[2];
  t.omega_est_B = Vec3(kOdd[0], kOdd[1], kOdd[3]);
  t.jets_on = 3;
  t.commands_rejected = 0xFFFFFFFFU;
  in.out.response_count = ComponentLimits::kCommandsPerStep;
  in.out.responses[7] = {4, 99, 12, 3, CommandStatus::BadArgument, 1};
  in.event_count = in.events.size();
  for (std::size_t e = 0; e < in.events.size(); ++e) {
    in.events[e] = {4,
                    e,
                    static_cast<std::uint16_t>(e % 13),
                    Severity::WarningHi,
                    {kOdd[e % 6], 1.0, 2.0, -3.0}};
  }
  static StepAnswer<JetCommand> out;
  out = roundTrip(MessageType::StepAnswer, in);
  CHECK(out.out.answered && out.out.command.run == 4);
  CHECK(out.out.command.on_ticks == in.out.command.on_ticks);
  CHECK(out.out.telemetry.mode == Mode::Safe && out.out.telemetry.faults == 0x81);
  CHECK(sameBits(out.out.telemetry.omega_est_B.x(), -0.0));
  CHECK(sameBits(out.out.telemetry.omega_est_B.y(), kOdd[1]));
  CHECK(out.out.telemetry.jets_on == 3 && out.out.telemetry.commands_rejected == 0xFFFFFFFFU);
  LONGS_EQUAL(ComponentLimits::kCommandsPerStep, out.out.response_count);
  CHECK(out.out.responses[7].status == CommandStatus::BadArgument &&
        out.out.responses[7].argument == 1 && out.out.responses[7].seq == 12);
  LONGS_EQUAL(in.events.size(), out.event_count);
  CHECK(out.events[64].step == 64 && out.events[64].severity == Severity::WarningHi);
  CHECK(sameBits(out.events[61].values[0], kOdd[61 % 6]));
}

TEST(Payloads, ShortLongOrOutOfRangeIsRefused) {
  StepAnswer<TorqueOut> answer;
  answer.out.telemetry.mode = Mode::Track;
  std::array<std::uint8_t, kMaxPayload> buffer{};
  Writer w(buffer.data(), buffer.size());
  put(w, answer);
  const std::size_t n = w.size();
  StepAnswer<TorqueOut> back;
  FrameView view;
  view.payload = buffer.data();
  view.length = n;
  CHECK(decodeMessage(view, back));
  view.length = n - 1;  // short
  CHECK(!decodeMessage(view, back));
  view.length = n + 1;  // a byte left over
  CHECK(!decodeMessage(view, back));
  view.length = n;
  buffer[1 + 4 + 8 + 3 * 8 + 4 + 8] = 2;  // the telemetry's mode: SAFE, the last one
  CHECK(decodeMessage(view, back) && back.out.telemetry.mode == Mode::Safe);
  buffer[1 + 4 + 8 + 3 * 8 + 4 + 8] = 3;  // no mode 3
  CHECK(!decodeMessage(view, back));
  Writer tiny(buffer.data(), 10);
  put(tiny, answer);
  CHECK(!tiny.ok());
}

namespace {
template <class M>
std::size_t bytesOf(const M& m) {
  std::array<std::uint8_t, kMaxPayload> buffer{};
  Writer w(buffer.data(), buffer.size());
  put(w, m);
  return w.size();
}
}  // namespace

// The sizes the documentation's bandwidth figures are computed from.
TEST(Payloads, SizesAreTheDocumentedOnes) {
  LONGS_EQUAL(kStateInBytes, bytesOf(StateIn{}));
  LONGS_EQUAL(kImuSampleBytes, bytesOf(ImuSample{}));
  LONGS_EQUAL(kTargetInBytes, bytesOf(TargetIn{}));
  LONGS_EQUAL(kTorqueOutBytes, bytesOf(TorqueOut{}));
  LONGS_EQUAL(kJetCommandBytes, bytesOf(JetCommand{}));
  LONGS_EQUAL(kCommandInBytes, bytesOf(CommandIn{}));
  LONGS_EQUAL(kResponseBytes, bytesOf(CommandResponse{}));
  LONGS_EQUAL(kEventBytes, bytesOf(EventRecord{}));
  LONGS_EQUAL(kTelemetryBytes, bytesOf(Telemetry{}));
  LONGS_EQUAL(stepAnswerBytes(kTorqueOutBytes, 0, 0), bytesOf(StepAnswer<TorqueOut>{}));
  LONGS_EQUAL(3 + kStateInBytes, bytesOf([] {
                StepRequest<StateIn> r;
                r.has_sample = true;
                return r;
              }()));
}
