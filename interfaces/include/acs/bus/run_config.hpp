// The run configuration the plant declares on acs/run_config before a run's first state, the
// FSW's word on it (acs/run_status), and its digest: FNV-1a 64 of the canonical encoding
// (ICD.md, "Run configuration").
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "acs/bus/wire.hpp"
#include "acs/component.hpp"

namespace acs::bus {

//! The vehicle of a run, as acs/run_config numbers it.
enum class VehicleKind : std::uint8_t { Ideal = 0, Csm = 1 };

struct RunConfig {
  std::uint32_t run = 0;
  VehicleKind vehicle = VehicleKind::Ideal;
  //! Free flight: the FSW flies its own controller, reference and platform settings (its
  //! flags); the run's timing and script are still the plant's.
  bool fsw_defaults = false;
  ComponentConfig component{};  //!< its controller, reference and csm.q_NP cross the bus
  double rate_hz = 50.0;        //!< [Hz] the control rate
  std::uint64_t last_step = 0;  //!< N: the run is steps 0 … N
  std::uint32_t script_commands = 0;
  std::uint64_t script_digest = 0;  //!< FNV-1a 64 of the command script (scriptDigest)
};

//! The FSW's word on a run (RunStatus.status).
enum class RunVerdict : std::uint8_t {
  Accepted = 0,   //!< flown; config_digest is the configuration's
  Refused = 1,    //!< the configuration is not one this FSW can fly (the reason says why)
  Busy = 2,       //!< the FSW serves another plant
  SecondFsw = 3,  //!< another FSW is on the domain
  Abandoned = 4,  //!< the FSW gave the run up (its plant went silent past its lease)
};

struct RunStatus {
  std::uint32_t run = 0;
  std::uint64_t config_digest = 0;
  RunVerdict verdict = RunVerdict::Accepted;
  std::string reason;  //!< empty when accepted; at most 240 bytes cross the bus
};

//! FNV-1a 64 over bytes fed in order; numbers little-endian in their IDL sizes.
class Fnv1a64 {
 public:
  void add(unsigned char byte) { hash_ = (hash_ ^ byte) * 0x100000001b3ULL; }
  template <class T>
  void addLittleEndian(T value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof value);
    for (std::size_t i = 0; i < sizeof value; ++i) {
      add(static_cast<unsigned char>(bits >> (8 * i)));
    }
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

//! The digest of everything but the run number: equal configurations have equal digests.
std::uint64_t digestOf(const RunConfig& config);

//! Adds one scripted command (its step, seq, opcode and six arguments) to a script's digest.
void addToScriptDigest(Fnv1a64& digest, std::uint64_t step, const CommandIn& command);

wire::RunConfig toWire(const RunConfig& c);
//! Why the sample is no configuration this FSW (flying `vehicle`) can fly, or "" (then
//! fromWire gives it; the component's own checks come on configure()).
std::string refusalOf(const wire::RunConfig& w, VehicleKind vehicle);
RunConfig fromWire(const wire::RunConfig& w);

wire::RunStatus toWire(const RunStatus& s);
RunStatus fromWire(const wire::RunStatus& w);

//! "ideal", "csm"
const char* vehicleName(VehicleKind vehicle);

}  // namespace acs::bus
