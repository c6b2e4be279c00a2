// acs-pil-record: the host side of the processor-in-the-loop comparison.
//
//   acs-pil-record header OUT.hpp
//       Runs the six study trials for both error kinds (default configuration otherwise:
//       feedback linearization on, simplified design inertia, scalar gains) through
//       sim::runTrial over a sim::DirectLink, records every StateIn and the TargetIn the
//       component received, and writes them as the recorded-input table of the Cortex-M7
//       image (format: tests/target/pil_inputs.hpp), with the six manifold trials as the
//       image's closed loops; and the six CSM trials for the three error kinds (the csm
//       component on sim::CsmPlant, 300 s at 10 Hz, the platform at N) with every IMU sample.
//   acs-pil-record compare LOG [--summary FILE]
//       Runs the same trials on the host again and compares the image's console output (LOG,
//       from QEMU): open loop, every torque bit-identical or within 1e-12 of the run's peak
//       torque; closed loop, the attitude within 1e-9 rad (acs::angleBetween) of the host's
//       at every step; CSM, every period's jet on-times identical in whole ticks. Prints the
//       figures (PIL-... lines, also to FILE); exit 0 on pass.
//   acs-pil-record selfcheck
//       The protocol on the host alone: replaying the recorded inputs into a fresh component
//       as the image does gives the host's torques bit for bit, and the comparison accepts
//       the host's own output in the image's format (and rejects a perturbed one).
//   acs-pil-record hostlog OUT
//       Writes the host's own output in the image's format (to diff with the image's log).
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "acs/component.hpp"
#include "acs/csm_vehicle.hpp"
#include "acs/sim/direct_link.hpp"
#include "acs/sim/summary.hpp"
#include "acs/sim/trial.hpp"
#include "acs/so3.hpp"
#include "pil_inputs.hpp"
#include "support/inputs.hpp"

using namespace acs;

namespace {

constexpr double kOpenLoopTolerance = 1e-12;   // relative to the run's peak torque
constexpr double kClosedLoopTolerance = 1e-9;  // [rad]

// ---- recording --------------------------------------------------------------------------

struct Recording {
  std::string name;  // trial<N>-<error kind>
  ErrorKind error = ErrorKind::Manifold;
  std::uint32_t run = 0;
  std::vector<TargetIn> targets;  // as commanded (one, before step 0)
  std::vector<StateIn> states;    // every state handed to the component
  std::vector<Vec3> torques;      // the host's answer to each
  std::vector<bool> answered;
  bool completed = false;
  double peak = 0.0;  // max over the run of max_i |u_i| [N·m]
};

const char* kindName(ErrorKind kind) { return sim::name(kind); }

// The study's default configuration (scalar gains) with the given error kind.
ComponentConfig studyConfig(ErrorKind kind) { return test::componentConfig(kind); }

// A Link for sim::runClosedLoop: the DirectLink, with every message it carries recorded.
class RecordingLink {
 public:
  explicit RecordingLink(AttitudeControlComponent& component) : inner_(component) {}
  void start(Recording& recording) { recording_ = &recording; }

  bool send(const CommandIn& command) { return inner_.send(command); }
  bool command(const TargetIn& target) {
    recording_->targets.push_back(target);
    return inner_.command(target);
  }

  bool exchange(const StateIn& state, TorqueOut& torque) {
    const bool ok = inner_.exchange(state, torque);
    const Vec3& torque_B = torque.torque_B;
    recording_->states.push_back(state);
    recording_->torques.push_back(torque_B);
    recording_->answered.push_back(ok);
    recording_->peak = std::max(recording_->peak, torque_B.cwiseAbs().maxCoeff());
    return ok;
  }

 private:
  sim::DirectLink<AttitudeControlComponent> inner_;
  Recording* recording_ = nullptr;
};

// Both error kinds (Euler first, as acs-trials orders them), the six trials each.
std::vector<Recording> record() {
  std::vector<Recording> out;
  const sim::Timing timing;
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    AttitudeControlComponent component;
    if (component.configure(studyConfig(kind)) != Status::Ok) {
      std::cerr << "acs-pil-record: the study configuration was rejected\n";
      std::exit(2);
    }
    RecordingLink link(component);
    std::uint32_t run = 1;
    for (const sim::RunSpec& spec : sim::studyTrials()) {
      Recording r;
      r.name = spec.name + "-" + kindName(kind);
      r.error = kind;
      r.run = run;
      link.start(r);
      r.completed = sim::runTrial(link, run, spec, timing, nullptr).outcome.completed;
      out.push_back(std::move(r));
      ++run;
    }
  }
  return out;
}

// ---- the CSM runs -------------------------------------------------------------------------

const sim::Timing kCsmTiming{10.0, 300.0};  // 3000 DAP periods

struct CsmRecording {
  std::string name;  // trial<N>-<error kind>
  pil::CsmRunConfig config;
  std::uint32_t run = 0;
  std::vector<TargetIn> targets;     // as commanded (one, before step 0)
  std::vector<ImuSample> samples;    // every sample handed to the component
  std::vector<JetCommand> commands;  // the host's answer to each
  std::vector<bool> answered;
  bool completed = false;
};

// A Link for sim::runClosedLoop: the DirectLink to the csm component, every message recorded.
class CsmRecordingLink {
 public:
  explicit CsmRecordingLink(CsmDapComponent& component) : inner_(component) {}
  void start(CsmRecording& recording) { recording_ = &recording; }

  bool send(const CommandIn& command) { return inner_.send(command); }
  bool command(const TargetIn& target) {
    recording_->targets.push_back(target);
    return inner_.command(target);
  }

  bool exchange(const ImuSample& sample, JetCommand& command) {
    const bool ok = inner_.exchange(sample, command);
    recording_->samples.push_back(sample);
    recording_->commands.push_back(command);
    recording_->answered.push_back(ok);
    return ok;
  }

 private:
  sim::DirectLink<CsmDapComponent> inner_;
  CsmRecording* recording_ = nullptr;
};

// The three error kinds (as acs-trials --error all orders them), the six study targets as csm
// slews each, the platform at N.
std::vector<CsmRecording> recordCsm() {
  std::vector<CsmRecording> out;
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold, ErrorKind::Gimbal}) {
    pil::CsmRunConfig config;
    config.error = kind;
    CsmDapComponent component;
    if (component.configure(pil::csmComponentConfig(config)) != Status::Ok) {
      std::cerr << "acs-pil-record: the csm configuration was rejected\n";
      std::exit(2);
    }
    CsmRecordingLink link(component);
    std::uint32_t run = 1;
    for (const sim::RunSpec& spec : sim::studyTrials()) {
      CsmRecording r;
      r.name = spec.name + "-" + kindName(kind) + "-csm";
      r.config = config;
      r.run = run;
      link.start(r);
      sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0});
      r.completed = sim::runTrial(link, plant, run, spec, kCsmTiming, nullptr).outcome.completed;
      out.push_back(std::move(r));
      ++run;
    }
  }
  return out;
}

//! What acs-pil-record records: the study's runs and the CSM runs.
struct Records {
  std::vector<Recording> study;
  std::vector<CsmRecording> csm;
};

Records recordAll() { return Records{record(), recordCsm()}; }

std::uint64_t bitsOf(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// ---- fingerprint of the records (FNV-1a, 64 bit) ---------------------------------------

class Fnv {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      hash_ = (hash_ ^ p[i]) * 0x100000001b3ULL;
    }
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void quat(const Quat& q) {
    f64(q.w());
    f64(q.x());
    f64(q.y());
    f64(q.z());
  }
  void vec(const Vec3& v) {
    f64(v.x());
    f64(v.y());
    f64(v.z());
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

std::uint64_t fingerprint(const Records& all) {
  Fnv h;
  for (const CsmRecording& r : all.csm) {
    h.bytes(r.name.data(), r.name.size());
    h.u64(static_cast<std::uint64_t>(r.config.error));
    for (double c : r.config.q_NP) {
      h.f64(c);
    }
    h.u64(r.run);
    for (const ImuSample& s : r.samples) {
      h.u64(s.step);
      h.f64(s.t_s);
      h.u64(static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.oga_cnt)) << 32 |
            static_cast<std::uint32_t>(s.iga_cnt));
      h.u64(static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.mga_cnt)) << 1 |
            (s.valid ? 1U : 0U));
    }
  }
  const std::vector<Recording>& recs = all.study;
  for (const Recording& r : recs) {
    h.bytes(r.name.data(), r.name.size());
    h.u64(static_cast<std::uint64_t>(r.error));
    h.u64(r.run);
    for (const TargetIn& t : r.targets) {
      h.u64(t.seq);
      h.quat(t.q_ND);
      h.vec(t.omega_DN_D);
      h.vec(t.omega_dot_DN_D);
    }
    for (const StateIn& s : r.states) {
      h.u64(s.run);
      h.u64(s.step);
      h.f64(s.t_s);
      h.quat(s.q_NB);
      h.vec(s.omega_BN_B);
    }
  }
  return h.value();
}

// ---- header -------------------------------------------------------------------------------

std::string hex(double v) {
  if (!std::isfinite(v)) {
    std::cerr << "acs-pil-record: a recorded value is not finite\n";
    std::exit(2);
  }
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

std::string hexQuat(const Quat& q) {
  return "{" + hex(q.w()) + ", " + hex(q.x()) + ", " + hex(q.y()) + ", " + hex(q.z()) + "}";
}

std::string hexVec(const Vec3& v) {
  return "{" + hex(v.x()) + ", " + hex(v.y()) + ", " + hex(v.z()) + "}";
}

std::string runConfig(const ComponentConfig& c) {
  const ControllerConfig& k = c.controller;
  std::ostringstream out;
  out << "RunConfig{ErrorKind::" << (k.error == ErrorKind::Euler ? "Euler" : "Manifold") << ", "
      << (k.feedback_linearization ? "true" : "false") << ", DesignInertia::"
      << (k.design_inertia == DesignInertia::Simplified ? "Simplified" : "Full")
      << ", GainShape::" << (k.gains == GainShape::Scalar ? "Scalar" : "Inertia") << ", "
      << hex(k.k_q) << ", " << hex(k.k_w) << "}";
  return out.str();
}

std::string targetRecord(const TargetIn& t) {
  return "{" + std::to_string(t.seq) + "u, " + hexQuat(t.q_ND) + ", " + hexVec(t.omega_DN_D) +
         ", " + hexVec(t.omega_dot_DN_D) + "}";
}

// The configuration the table's RunConfig can carry must be the whole configuration.
bool representable(const ComponentConfig& c) {
  const ComponentConfig plain;
  return !c.controller.torque_limited && c.reference.kind == plain.reference.kind;
}

// A CSM run fits the table when each sample's step is its index, its time index * h, and
// its run the run's.
bool representable(const CsmRecording& r) {
  bool ok = r.targets.size() == 1 && !r.samples.empty();
  for (std::size_t k = 0; ok && k < r.samples.size(); ++k) {
    const ImuSample& s = r.samples[k];
    ok = s.step == k && bitsOf(s.t_s) == bitsOf(kCsmTiming.time(k)) && s.run == r.run;
  }
  return ok;
}

std::string csmRunConfig(const pil::CsmRunConfig& c) {
  const char* const kinds[] = {"Euler", "Manifold", "Gimbal"};
  return std::string("CsmRunConfig{ErrorKind::") + kinds[static_cast<int>(c.error)] + ", {" +
         hex(c.q_NP[0]) + ", " + hex(c.q_NP[1]) + ", " + hex(c.q_NP[2]) + ", " + hex(c.q_NP[3]) +
         "}}";
}

// The CSM runs' samples and their table, after the study's; false when one does not fit.
bool writeCsmTable(const std::vector<CsmRecording>& runs, std::ostringstream& out) {
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!representable(runs[i])) {
      std::cerr << "acs-pil-record: run " << runs[i].name << " cannot be written as a csm run\n";
      return false;
    }
    out << "\n// " << runs[i].name << ": the IMU samples (oga, iga, mga, valid)\n"
        << "inline constexpr ImuRecord kImu" << i << "[] = {\n";
    for (const ImuSample& s : runs[i].samples) {
      out << "    {" << s.oga_cnt << ", " << s.iga_cnt << ", " << s.mga_cnt << ", "
          << (s.valid ? "true" : "false") << "},\n";
    }
    out << "};\n";
  }
  out << "\ninline constexpr CsmRun kCsm[] = {\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const CsmRecording& r = runs[i];
    out << "    {\"" << r.name << "\", " << csmRunConfig(r.config) << ", " << r.run << "u, "
        << targetRecord(r.targets[0]) << ", " << hex(kCsmTiming.h()) << ", kImu" << i << ", "
        << r.samples.size() << "},\n";
  }
  out << "};\n";
  return true;
}

int writeHeader(const std::string& path) {
  const Records all = recordAll();
  const std::vector<Recording>& recs = all.study;
  const sim::Timing timing;
  std::ostringstream out;
  out << "// Generated by acs-pil-record (tests/target/host/pil_record.cpp) from the host's runs:\n"
         "// do not edit. Format: tests/target/pil_inputs.hpp. Open loop: the six study trials\n"
         "// for both error kinds, every state and target the component received; closed loop:\n"
         "// the six manifold trials; csm: the six CSM trials for the three error kinds, every "
         "IMU\n"
         "// sample.\n"
         "#pragma once\n\n#include \"pil_inputs.hpp\"\n\nnamespace acs::pil::recorded {\n";
  std::size_t index = 0;
  for (const Recording& r : recs) {
    if (!representable(studyConfig(r.error)) || r.targets.size() != 1 || r.states.empty()) {
      std::cerr << "acs-pil-record: run " << r.name << " cannot be written as a table run\n";
      return 2;
    }
    out << "\n// " << r.name << "\ninline constexpr TargetRecord kTargets" << index
        << "[] = {\n    " << targetRecord(r.targets[0]) << ",\n};\n";
    out << "inline constexpr StepRecord kSteps" << index << "[] = {\n";
    for (std::size_t k = 0; k < r.states.size(); ++k) {
      const StateIn& s = r.states[k];
      // The executive hands the target to the component with the first state of the run.
      out << "    {true, " << s.run << "u, " << s.step << "u, " << hex(s.t_s) << ", "
          << hexQuat(s.q_NB) << ", " << hexVec(s.omega_BN_B) << ", " << (k == 0 ? 0 : -1) << "},\n";
    }
    out << "};\n";
    ++index;
  }
  out << "\ninline constexpr Run kRuns[] = {\n";
  index = 0;
  for (const Recording& r : recs) {
    out << "    {\"" << r.name << "\", " << runConfig(studyConfig(r.error)) << ", kTargets" << index
        << ", 1, kSteps" << index << ", " << r.states.size() << "},\n";
    ++index;
  }
  out << "};\n\ninline constexpr ClosedLoopRun kClosedLoop[] = {\n";
  std::size_t closed = 0;
  for (const Recording& r : recs) {
    if (r.error == ErrorKind::Manifold) {
      out << "    {\"" << r.name << "\", " << runConfig(studyConfig(r.error)) << ", " << r.run
          << "u, " << targetRecord(r.targets[0]) << ", " << hex(timing.h()) << ", "
          << timing.lastStep() << "u},\n";
      ++closed;
    }
  }
  out << "};\n";
  if (!writeCsmTable(all.csm, out)) {
    return 2;
  }
  char fp[32];
  std::snprintf(fp, sizeof fp, "0x%016" PRIx64 "ULL", fingerprint(all));
  out << "\ninline constexpr Table kTable = {kRuns, " << recs.size() << ", kClosedLoop, " << closed
      << ", " << fp << ", kCsm, " << all.csm.size() << "};\n\n}  // namespace acs::pil::recorded\n";

  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::trunc);
    file << out.str();
    if (!file) {
      std::cerr << "acs-pil-record: cannot write " << tmp << "\n";
      return 2;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::cerr << "acs-pil-record: cannot write " << path << "\n";
    return 2;
  }
  std::size_t steps = 0;
  for (const Recording& r : recs) {
    steps += r.states.size();
  }
  std::size_t samples = 0;
  for (const CsmRecording& r : all.csm) {
    samples += r.samples.size();
  }
  std::cout << "acs-pil-record: " << path << ": " << recs.size() << " runs, " << steps
            << " recorded steps, " << closed << " closed loops, " << all.csm.size()
            << " csm runs of " << samples << " IMU samples, fingerprint " << fp << "\n";
  return 0;
}

// ---- the image's output ---------------------------------------------------------------------

struct TargetOpenLoopRow {
  bool answered = false;
  Vec3 torque = Vec3::Zero();
};

struct TargetClosedLoopRow {
  Quat q = Quat::Identity();
  Vec3 omega = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};

struct TargetLog {
  bool has_table = false;
  std::uint64_t fingerprint = 0;
  std::map<std::size_t, std::map<std::size_t, TargetOpenLoopRow>> open;        // run -> record
  std::map<std::size_t, std::map<std::uint64_t, TargetClosedLoopRow>> closed;  // run -> k
  std::map<std::size_t, bool> closed_completed;
  std::map<std::size_t, std::map<std::size_t, JetCommand>> csm;  // csm run -> k (on-times)
  std::map<std::size_t, std::map<std::size_t, bool>> csm_answered;
  bool pass_line = false;
  bool fail_line = false;
  std::vector<std::string> problems;
};

bool parseDouble(const std::string& token, double& value) {
  const char* begin = token.c_str();
  char* end = nullptr;
  value = std::strtod(begin, &end);
  return end != begin && *end == '\0';
}

bool parseDoubles(std::istringstream& in, double* values, int n) {
  for (int i = 0; i < n; ++i) {
    std::string token;
    if (!(in >> token) || !parseDouble(token, values[i])) {
      return false;
    }
  }
  return true;
}

TargetLog parseLog(std::istream& in) {
  TargetLog log;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    auto bad = [&] {
      log.problems.push_back("line " + std::to_string(number) + " unreadable: " + line);
    };
    if (tag == "TABLE") {
      std::string fp;
      words >> fp;
      if (fp.rfind("fingerprint=", 0) != 0) {
        bad();
        continue;
      }
      log.has_table = true;
      log.fingerprint = std::strtoull(fp.c_str() + 12, nullptr, 16);
    } else if (tag == "OL") {
      std::size_t run = 0;
      std::size_t record = 0;
      int answered = 0;
      double u[3];
      if (!(words >> run >> record >> answered) || !parseDoubles(words, u, 3)) {
        bad();
        continue;
      }
      log.open[run][record] = {answered == 1, Vec3(u[0], u[1], u[2])};
    } else if (tag == "CLT") {
      std::size_t run = 0;
      std::uint64_t k = 0;
      double v[10];
      if (!(words >> run >> k) || !parseDoubles(words, v, 10)) {
        bad();
        continue;
      }
      log.closed[run][k] = {Quat(v[0], v[1], v[2], v[3]), Vec3(v[4], v[5], v[6]),
                            Vec3(v[7], v[8], v[9])};
    } else if (tag == "CSM") {
      std::size_t run = 0;
      std::size_t k = 0;
      int answered = 0;
      JetCommand c;
      bool read = static_cast<bool>(words >> run >> k >> answered);
      for (std::uint16_t& ticks : c.on_ticks) {
        read = read && static_cast<bool>(words >> ticks);
      }
      if (!read) {
        bad();
        continue;
      }
      log.csm[run][k] = c;
      log.csm_answered[run][k] = answered == 1;
    } else if (tag == "CLT-END") {
      std::size_t run = 0;
      std::string completed;
      words >> run >> completed;
      log.closed_completed[run] = completed == "completed=1";
    } else if (tag == "ACS-PIL") {
      std::string verdict;
      words >> verdict;
      log.pass_line = log.pass_line || verdict == "PASS";
      log.fail_line = log.fail_line || verdict == "FAIL";
    } else if (line.find("FAULT") != std::string::npos) {
      log.problems.push_back("the image faulted: " + line);
    }
  }
  return log;
}

// ---- comparison ---------------------------------------------------------------------------

// Distance in units in the last place: doubles mapped to integers in their order (±0 → 0).
std::uint64_t ulps(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) {
    return std::isnan(a) && std::isnan(b) ? 0 : std::numeric_limits<std::uint64_t>::max();
  }
  auto key = [](double v) {
    const std::uint64_t bits = bitsOf(v);
    const auto magnitude = static_cast<std::int64_t>(bits & 0x7fffffffffffffffULL);
    return (bits >> 63) != 0 ? -magnitude : magnitude;
  };
  const std::int64_t ka = key(a);
  const std::int64_t kb = key(b);
  return ka > kb ? static_cast<std::uint64_t>(ka) - static_cast<std::uint64_t>(kb)
                 : static_cast<std::uint64_t>(kb) - static_cast<std::uint64_t>(ka);
}

std::string fmt(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

struct Report {
  std::ostringstream text;
  bool pass = true;
  void line(const std::string& s) { text << s << "\n"; }
  void fail(const std::string& s) {
    pass = false;
    text << "PIL-PROBLEM " << s << "\n";
  }
};

void compareOpenLoop(const std::vector<Recording>& recs, const TargetLog& log, Report& rep) {
  std::size_t torques = 0;
  std::size_t identical_torques = 0;
  std::size_t components = 0;
  std::size_t identical_components = 0;
  std::uint64_t max_ulps = 0;
  std::string max_ulps_where = "-";
  double max_over_peak = 0.0;
  double max_peak_ulps = 0.0;  // largest difference in units of the last place of the peak
  // Component differences in ulps: 0, 1, 2-4, 5-16, 17-1024, more.
  constexpr std::uint64_t kBucketTop[] = {0, 1, 4, 16, 1024};
  std::size_t buckets[6] = {};
  double largest_far_component = 0.0;  // max |u_i| / peak among components over 1024 ulps
  for (std::size_t run = 0; run < recs.size(); ++run) {
    const Recording& r = recs[run];
    const auto found = log.open.find(run);
    const std::size_t printed = found == log.open.end() ? 0 : found->second.size();
    if (printed != r.states.size()) {
      rep.fail("open loop " + r.name + ": the image printed " + std::to_string(printed) + " of " +
               std::to_string(r.states.size()) + " torques");
    }
    std::size_t run_identical = 0;
    std::uint64_t run_ulps = 0;
    double run_abs = 0.0;
    for (std::size_t i = 0; i < r.states.size() && found != log.open.end(); ++i) {
      const auto row = found->second.find(i);
      if (row == found->second.end()) {
        continue;
      }
      ++torques;
      if (row->second.answered != r.answered[i]) {
        rep.fail("open loop " + r.name + " step " + std::to_string(i) + ": answered differs");
      }
      bool identical = true;
      for (int c = 0; c < 3; ++c) {
        const double host = r.torques[i][c];
        const double target = row->second.torque[c];
        ++components;
        if (bitsOf(host) == bitsOf(target)) {
          ++identical_components;
        } else {
          identical = false;
        }
        const std::uint64_t u = ulps(host, target);
        const double diff = std::fabs(host - target);
        std::size_t bucket = 0;
        while (bucket < 5 && u > kBucketTop[bucket]) {
          ++bucket;
        }
        ++buckets[bucket];
        if (bucket == 5 && r.peak > 0.0) {
          largest_far_component = std::max(largest_far_component, std::fabs(host) / r.peak);
        }
        const double peak_ulp =
            std::nextafter(r.peak, std::numeric_limits<double>::infinity()) - r.peak;
        max_peak_ulps = std::max(max_peak_ulps, diff / peak_ulp);
        run_ulps = std::max(run_ulps, u);
        run_abs = std::max(run_abs, diff);
        if (u > max_ulps) {
          max_ulps = u;
          max_ulps_where = r.name + " step " + std::to_string(i) + " axis " + std::to_string(c);
        }
        if (!(diff <= kOpenLoopTolerance * r.peak)) {
          rep.fail("open loop " + r.name + " step " + std::to_string(i) + " axis " +
                   std::to_string(c) + ": host " + hex(host) + " target " +
                   (std::isfinite(target) ? hex(target) : std::string("non-finite")) +
                   " differ by more than 1e-12 of the peak torque " + fmt("%.6g", r.peak));
        }
      }
      if (identical) {
        ++identical_torques;
        ++run_identical;
      }
    }
    const double run_rel = r.peak > 0.0 ? run_abs / r.peak : run_abs;
    max_over_peak = std::max(max_over_peak, run_rel);
    rep.line("PIL-OL run=" + std::to_string(run) + " " + r.name +
             " steps=" + std::to_string(r.states.size()) + " peak_Nm=" + fmt("%.6g", r.peak) +
             " bit_identical=" + std::to_string(run_identical) + "/" + std::to_string(printed) +
             " max_ulps=" + std::to_string(run_ulps) + " max_abs_Nm=" + fmt("%.3g", run_abs) +
             " max_over_peak=" + fmt("%.3g", run_rel));
  }
  rep.line("PIL-OL-SUMMARY runs=" + std::to_string(recs.size()) + " torques=" +
           std::to_string(torques) + " bit_identical_torques=" + std::to_string(identical_torques) +
           " components=" + std::to_string(components) + " bit_identical_components=" +
           std::to_string(identical_components) + " max_ulps=" + std::to_string(max_ulps) + " (" +
           max_ulps_where + ") max_diff_in_peak_ulps=" + fmt("%.1f", max_peak_ulps) +
           " max_diff_over_peak=" + fmt("%.3g", max_over_peak) + " tolerance=1e-12");
  rep.line("PIL-OL-ULPS components_by_ulps 0:" + std::to_string(buckets[0]) +
           " 1:" + std::to_string(buckets[1]) + " 2-4:" + std::to_string(buckets[2]) +
           " 5-16:" + std::to_string(buckets[3]) + " 17-1024:" + std::to_string(buckets[4]) +
           " >1024:" + std::to_string(buckets[5]) + "; every component over 1024 ulps is at most " +
           fmt("%.3g", largest_far_component) + " of its run's peak torque");
}

void compareClosedLoop(const std::vector<Recording>& recs, const TargetLog& log, Report& rep) {
  std::size_t index = 0;
  std::size_t steps = 0;
  std::size_t identical = 0;
  double max_angle = 0.0;
  std::string where = "-";
  for (const Recording& r : recs) {
    if (r.error != ErrorKind::Manifold) {
      continue;
    }
    const auto found = log.closed.find(index);
    const std::size_t printed = found == log.closed.end() ? 0 : found->second.size();
    const auto completed = log.closed_completed.find(index);
    if (completed == log.closed_completed.end() || !completed->second) {
      rep.fail("closed loop " + r.name + ": the image did not complete the run");
    }
    if (printed != r.states.size()) {
      rep.fail("closed loop " + r.name + ": the image printed " + std::to_string(printed) + " of " +
               std::to_string(r.states.size()) + " steps");
    }
    double run_angle = 0.0;
    std::size_t run_identical = 0;
    std::uint64_t first_difference = std::numeric_limits<std::uint64_t>::max();
    for (std::size_t k = 0; k < r.states.size() && found != log.closed.end(); ++k) {
      const auto row = found->second.find(r.states[k].step);
      if (row == found->second.end()) {
        continue;
      }
      ++steps;
      const Quat& host = r.states[k].q_NB;
      const Quat& target = row->second.q;
      const bool same =
          host.coeffs() == target.coeffs() && r.states[k].omega_BN_B == row->second.omega;
      if (same) {
        ++run_identical;
      } else if (first_difference == std::numeric_limits<std::uint64_t>::max()) {
        first_difference = r.states[k].step;
      }
      const double angle = angleBetween(target, host);
      if (!(angle <= kClosedLoopTolerance)) {
        rep.fail("closed loop " + r.name + " step " + std::to_string(r.states[k].step) +
                 ": attitude differs by " + fmt("%.3g", angle) + " rad > 1e-9");
      }
      if (angle > run_angle) {
        run_angle = angle;
      }
      if (angle > max_angle) {
        max_angle = angle;
        where = r.name + " step " + std::to_string(r.states[k].step);
      }
    }
    identical += run_identical;
    rep.line("PIL-CL run=" + std::to_string(index) + " " + r.name +
             " steps=" + std::to_string(printed) +
             " bit_identical_states=" + std::to_string(run_identical) + " first_difference_step=" +
             (first_difference == std::numeric_limits<std::uint64_t>::max()
                  ? std::string("none")
                  : std::to_string(first_difference)) +
             " max_attitude_diff_rad=" + fmt("%.3g", run_angle));
    ++index;
  }
  rep.line("PIL-CL-SUMMARY runs=" + std::to_string(index) + " steps=" + std::to_string(steps) +
           " bit_identical_states=" + std::to_string(identical) +
           " max_attitude_diff_rad=" + fmt("%.3g", max_angle) + " (" + where + ") tolerance=1e-9");
}

std::string ticksText(const JetCommand& c) {
  std::string text;
  for (std::uint16_t ticks : c.on_ticks) {
    text += (text.empty() ? "" : " ") + std::to_string(ticks);
  }
  return text;
}

// Every period's on-times of every jet, whole ticks: identical, or the difference is shown.
void compareCsm(const std::vector<CsmRecording>& runs, const TargetLog& log, Report& rep) {
  std::size_t periods = 0;
  std::size_t identical = 0;
  std::size_t firing = 0;
  int max_ticks = 0;
  for (std::size_t run = 0; run < runs.size(); ++run) {
    const CsmRecording& r = runs[run];
    const auto found = log.csm.find(run);
    const std::size_t printed = found == log.csm.end() ? 0 : found->second.size();
    if (printed != r.samples.size()) {
      rep.fail("csm " + r.name + ": the image printed " + std::to_string(printed) + " of " +
               std::to_string(r.samples.size()) + " periods");
    }
    std::size_t run_identical = 0;
    for (std::size_t k = 0; k < r.samples.size() && found != log.csm.end(); ++k) {
      const auto row = found->second.find(k);
      if (row == found->second.end()) {
        continue;
      }
      ++periods;
      const JetCommand& host = r.commands[k];
      bool same = log.csm_answered.at(run).at(k) == r.answered[k];
      for (std::size_t j = 0; j < host.on_ticks.size(); ++j) {
        const int d = std::abs(int{host.on_ticks[j]} - int{row->second.on_ticks[j]});
        max_ticks = std::max(max_ticks, d);
        same = same && d == 0;
      }
      firing += ticksText(host) == ticksText(JetCommand{}) ? 0 : 1;
      if (same) {
        ++run_identical;
      } else {
        rep.fail("csm " + r.name + " period " + std::to_string(k) + ": host on-times " +
                 ticksText(host) + ", target " + ticksText(row->second));
      }
    }
    identical += run_identical;
    rep.line("PIL-CSM run=" + std::to_string(run) + " " + r.name +
             " periods=" + std::to_string(printed) + " identical=" + std::to_string(run_identical));
  }
  rep.line("PIL-CSM-SUMMARY runs=" + std::to_string(runs.size()) + " periods=" +
           std::to_string(periods) + " identical_periods=" + std::to_string(identical) +
           " periods_firing=" + std::to_string(firing) +
           " max_tick_difference=" + std::to_string(max_ticks) + " tolerance=0");
}

Report compare(const Records& all, const TargetLog& log) {
  const std::vector<Recording>& recs = all.study;
  Report rep;
  for (const std::string& p : log.problems) {
    rep.fail(p);
  }
  const std::uint64_t expected = fingerprint(all);
  if (!log.has_table) {
    rep.fail("the image printed no TABLE line: no recorded-input table compiled in");
  } else if (log.fingerprint != expected) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "0x%016" PRIx64 " (host now 0x%016" PRIx64 ")",
                  log.fingerprint, expected);
    rep.fail(std::string("stale table: the image was built from records ") + buffer +
             "; rebuild the cortex-m7 build");
  }
  if (!log.pass_line || log.fail_line) {
    rep.fail("the image did not report ACS-PIL PASS");
  }
  compareOpenLoop(recs, log, rep);
  compareClosedLoop(recs, log, rep);
  compareCsm(all.csm, log, rep);
  rep.line(std::string("PIL-COMPARE ") + (rep.pass ? "PASS" : "FAIL"));
  return rep;
}

int compareCommand(const std::string& log_path, const std::string& summary_path) {
  std::ifstream in(log_path);
  if (!in) {
    std::cerr << "acs-pil-record: cannot read " << log_path << "\n";
    return 2;
  }
  const Report rep = compare(recordAll(), parseLog(in));
  std::cout << rep.text.str();
  if (!summary_path.empty()) {
    std::ofstream out(summary_path, std::ios::trunc);
    out << rep.text.str();
  }
  return rep.pass ? 0 : 1;
}

// ---- self-check on the host -----------------------------------------------------------------

// The CSM runs as the image prints them, by replaying the recorded IMU samples into a fresh
// csm component exactly as pil_main.cpp does; true when that gives the host's on-times.
bool csmHostLog(const std::vector<CsmRecording>& runs, std::ostringstream& out) {
  bool identical = true;
  CsmDapComponent component;
  for (std::size_t run = 0; run < runs.size(); ++run) {
    const CsmRecording& r = runs[run];
    component.configure(pil::csmComponentConfig(r.config));
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      const CsmDapComponent::Out o =
          component.step(&r.samples[k], k == 0 ? &r.targets[0] : nullptr);
      identical =
          identical && o.answered == r.answered[k] && o.command.on_ticks == r.commands[k].on_ticks;
      out << "CSM " << run << " " << k << (o.answered ? " 1 " : " 0 ") << ticksText(o.command)
          << "\n";
    }
    out << "CSM-END " << run << " samples=" << r.samples.size() << "\n";
  }
  return identical;
}

// What the image prints, produced on the host: the open loops by replaying the records into
// a fresh component exactly as pil_main.cpp does, the closed loop from the host's own run.
std::string hostLog(const Records& all, bool& replay_identical) {
  const std::vector<Recording>& recs = all.study;
  std::ostringstream out;
  char fp[32];
  std::snprintf(fp, sizeof fp, "0x%016" PRIx64, fingerprint(all));
  out << "TABLE fingerprint=" << fp << " runs=" << recs.size()
      << " closed_loop=6 csm=" << all.csm.size() << "\n";
  replay_identical = true;
  AttitudeControlComponent component;
  for (std::size_t run = 0; run < recs.size(); ++run) {
    const Recording& r = recs[run];
    component.configure(studyConfig(r.error));
    for (std::size_t i = 0; i < r.states.size(); ++i) {
      const AttitudeControlComponent::Out o =
          component.step(&r.states[i], i == 0 ? &r.targets[0] : nullptr);
      const Vec3& u = o.command.torque_B;
      replay_identical = replay_identical && o.answered == r.answered[i] &&
                         bitsOf(u.x()) == bitsOf(r.torques[i].x()) &&
                         bitsOf(u.y()) == bitsOf(r.torques[i].y()) &&
                         bitsOf(u.z()) == bitsOf(r.torques[i].z());
      out << "OL " << run << " " << i << (o.answered ? " 1 " : " 0 ") << hex(u.x()) << " "
          << hex(u.y()) << " " << hex(u.z()) << "\n";
    }
  }
  std::size_t index = 0;
  for (const Recording& r : recs) {
    if (r.error != ErrorKind::Manifold) {
      continue;
    }
    for (std::size_t k = 0; k < r.states.size(); ++k) {
      const StateIn& s = r.states[k];
      out << "CLT " << index << " " << s.step << " " << hex(s.q_NB.w()) << " " << hex(s.q_NB.x())
          << " " << hex(s.q_NB.y()) << " " << hex(s.q_NB.z()) << " " << hex(s.omega_BN_B.x()) << " "
          << hex(s.omega_BN_B.y()) << " " << hex(s.omega_BN_B.z()) << " " << hex(r.torques[k].x())
          << " " << hex(r.torques[k].y()) << " " << hex(r.torques[k].z()) << "\n";
    }
    out << "CLT-END " << index << (r.completed ? " completed=1" : " completed=0")
        << " steps=" << r.states.size() << "\n";
    ++index;
  }
  replay_identical = csmHostLog(all.csm, out) && replay_identical;
  out << "ACS-PIL PASS\n";
  return out.str();
}

// The first command of a run that fires a jet for less than a whole period.
const JetCommand& firstFiring(const CsmRecording& r) {
  for (const JetCommand& c : r.commands) {
    for (std::uint16_t ticks : c.on_ticks) {
      if (ticks > 0 && ticks < 160) {
        return c;
      }
    }
  }
  return r.commands.front();
}

std::string replaceFirst(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at != std::string::npos) {
    text.replace(at, from.size(), to);
  }
  return text;
}

int selfcheck() {
  const Records all = recordAll();
  const std::vector<Recording>& recs = all.study;
  bool ok = true;
  auto check = [&](bool condition, const std::string& what) {
    std::cout << (condition ? "ok    " : "FAIL  ") << what << "\n";
    ok = ok && condition;
  };
  check(recs.size() == 12, "12 recorded runs (6 trials x 2 error kinds)");
  bool complete = true;
  for (const Recording& r : recs) {
    complete = complete && r.completed && r.states.size() == 1001 && r.targets.size() == 1;
  }
  check(complete, "every run completed 1001 steps with one target");
  bool csm_complete = all.csm.size() == 18;
  for (const CsmRecording& r : all.csm) {
    csm_complete = csm_complete && r.completed && r.samples.size() == 3001 && representable(r);
  }
  check(csm_complete, "18 csm runs (6 trials x 3 error kinds) of 3001 periods, each one table run");

  bool replay_identical = false;
  const std::string log = hostLog(all, replay_identical);
  check(replay_identical,
        "replaying the records into a fresh component gives the host's torques bit for bit and "
        "its jet on-times tick for tick");

  std::istringstream in(log);
  const Report same = compare(all, parseLog(in));
  check(same.pass && same.text.str().find("max_ulps=0 ") != std::string::npos &&
            same.text.str().find("max_attitude_diff_rad=0 ") != std::string::npos &&
            same.text.str().find("identical_periods=54018 ") != std::string::npos,
        "the comparison accepts the host's own output with 0 ulps, 0 rad and every csm period");

  // One torque one ulp off: reported, still within tolerance.
  const Recording& r = recs[2];
  const std::string exact = "OL 2 500 1 " + hex(r.torques[500].x()) + " ";
  const double nudged = std::nextafter(r.torques[500].x(), 1e300);
  std::istringstream one(replaceFirst(log, exact, "OL 2 500 1 " + hex(nudged) + " "));
  const Report one_ulp = compare(all, parseLog(one));
  check(one_ulp.pass && one_ulp.text.str().find("PIL-OL-SUMMARY") != std::string::npos &&
            one_ulp.text.str().find(" max_ulps=1 ") != std::string::npos,
        "a torque 1 ulp off is counted (max_ulps=1) and passes");

  // A torque off by 1e-9 of the peak: rejected.
  std::istringstream far(
      replaceFirst(log, exact, "OL 2 500 1 " + hex(r.torques[500].x() + 1e-9 * r.peak) + " "));
  check(!compare(all, parseLog(far)).pass, "a torque off by 1e-9 of the peak fails");

  // A missing closed-loop row and a stale fingerprint: rejected.
  std::istringstream missing(replaceFirst(log, "CLT 3 1000 ", "XX 3 1000 "));
  check(!compare(all, parseLog(missing)).pass, "a missing closed-loop step fails");
  std::istringstream stale(replaceFirst(log, "TABLE fingerprint=0x", "TABLE fingerprint=0x1"));
  check(!compare(all, parseLog(stale)).pass, "a stale table (fingerprint) fails");

  // One jet one tick longer in one csm period, and a missing csm period: rejected.
  const JetCommand& fired = firstFiring(all.csm[7]);
  const std::string row = " 1 " + ticksText(fired) + "\n";
  JetCommand longer = fired;
  for (std::uint16_t& ticks : longer.on_ticks) {
    ticks = static_cast<std::uint16_t>(ticks > 0 && ticks < 160 ? ticks + 1 : ticks);
  }
  const std::string where = "CSM 7 " + std::to_string(&fired - all.csm[7].commands.data());
  std::istringstream tick(replaceFirst(log, where + row, where + " 1 " + ticksText(longer) + "\n"));
  check(!compare(all, parseLog(tick)).pass, "a csm on-time one tick off fails");
  std::istringstream lost(replaceFirst(log, "CSM 4 2999 ", "XX 4 2999 "));
  check(!compare(all, parseLog(lost)).pass, "a missing csm period fails");
  return ok ? 0 : 1;
}

int usage() {
  std::cerr
      << "usage: acs-pil-record header OUT.hpp\n"
         "       acs-pil-record compare LOG [--summary FILE]\n"
         "       acs-pil-record selfcheck\n"
         "       acs-pil-record hostlog OUT   (the host's own output in the image's format)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "header") {
    return writeHeader(args[1]);
  }
  if (args.size() == 2 && args[0] == "compare") {
    return compareCommand(args[1], "");
  }
  if (args.size() == 4 && args[0] == "compare" && args[2] == "--summary") {
    return compareCommand(args[1], args[3]);
  }
  if (args.size() == 1 && args[0] == "selfcheck") {
    return selfcheck();
  }
  if (args.size() == 2 && args[0] == "hostlog") {
    bool replay_identical = false;
    std::ofstream out(args[1], std::ios::trunc);
    out << hostLog(recordAll(), replay_identical);
    return out && replay_identical ? 0 : 1;
  }
  return usage();
}
