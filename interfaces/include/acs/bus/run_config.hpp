// The run configuration the plant declares on acs/run_config before a run's first state, the
// FSW's word on it (acs/run_status), and its digest: FNV-1a 64 of the canonical encoding
// (ICD.md, "Run configuration").
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "acs/bus/run_messages.hpp"
#include "acs/bus/wire.hpp"

namespace acs::bus {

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
