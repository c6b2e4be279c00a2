#include "acs/sim/dispersions.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

#include "acs/mass_properties.hpp"
#include "acs/so3.hpp"

namespace acs::sim {

bool Dispersions::beyondTargets() const {
  return inertia.any() || attitude != AttitudeDraw::Fixed ||
         q_NB_0.coeffs() != Quat::Identity().coeffs() ||
         (rate == RateDraw::Ball && rate_rad_s > 0.0);
}

SplitMix64 sampleStream(std::uint64_t seed, std::uint64_t index, DrawFamily family) {
  // Each step is a bijection, so distinct (index, family) give distinct stream seeds.
  return SplitMix64(mix64(mix64(mix64(seed) + index) + static_cast<std::uint64_t>(family)));
}

bool physicalInertia(const Mat3& J_B) {
  if (!J_B.allFinite() || J_B != J_B.transpose()) {
    return false;
  }
  const Vec3 lambda =
      Eigen::SelfAdjointEigenSolver<Mat3>(J_B, Eigen::EigenvaluesOnly).eigenvalues();  // ascending
  return lambda(0) > 0.0 && lambda(0) + lambda(1) >= lambda(2);
}

namespace {

// N standard normals from `rng`, in Box–Muller pairs.
template <std::size_t N>
std::array<double, N> normals(SplitMix64& rng) {
  static_assert(N % 2 == 0, "normals come in pairs");
  std::array<double, N> z{};
  for (std::size_t k = 0; k < N; k += 2) {
    normalPair(rng, z[k], z[k + 1]);
  }
  return z;
}

// N standard normals of sample i's stream of a family.
template <std::size_t N>
std::array<double, N> normals(std::uint64_t seed, std::uint64_t index, DrawFamily family) {
  SplitMix64 rng = sampleStream(seed, index, family);
  return normals<N>(rng);
}

// One draw of InertiaScatter's tensor, symmetric to the last bit.
Mat3 scatteredInertia(const Mat3& J_nominal_B, const InertiaScatter& s, SplitMix64& rng) {
  const std::array<double, 10> z = normals<10>(rng);
  Mat3 J = J_nominal_B;
  for (int i = 0; i < 3; ++i) {
    J(i, i) *= 1.0 + s.moment * z[i];
  }
  constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int p = 0; p < 3; ++p) {
    const auto [a, b] = kPairs[p];
    J(a, b) = J(b, a) = J_nominal_B(a, b) * (1.0 + s.product * z[3 + p]);
  }
  // Rotating the tensor by R rotates its principal axes by R and keeps its moments.
  const Mat3 R = Exp(s.axis_rad * Vec3(z[6], z[7], z[8])).toRotationMatrix();
  const Mat3 rotated = R * J * R.transpose();
  return 0.5 * (rotated + rotated.transpose());
}

}  // namespace

InertiaDraw drawInertia(const Mat3& J_nominal_B, const InertiaScatter& scatter, SplitMix64& rng) {
  InertiaDraw d;
  for (d.redraws = 0; d.redraws < kMaxInertiaDraws; ++d.redraws) {
    d.J_B = scatteredInertia(J_nominal_B, scatter, rng);
    if (physicalInertia(d.J_B)) {
      d.physical = true;
      return d;
    }
  }
  return d;
}

namespace {
std::optional<JetFailure> drawFailure(double probability, SplitMix64 rng, double slew_s) {
  const double fails = rng.uniform();
  const double jet = rng.uniform();
  const double when = rng.uniform();
  if (!(fails < probability)) {
    return std::nullopt;
  }
  return JetFailure{static_cast<int>(jet * rcs::kJets), when * slew_s};
}
}  // namespace

JetFailures drawFailures(const FailureDesign& design, std::uint64_t seed, std::uint64_t index,
                         double slew_s) {
  JetFailures f = design.fixed;
  if (design.off_probability > 0.0) {
    f.off =
        drawFailure(design.off_probability, sampleStream(seed, index, DrawFamily::FailOff), slew_s);
  }
  if (design.on_probability > 0.0) {
    f.on =
        drawFailure(design.on_probability, sampleStream(seed, index, DrawFamily::FailOn), slew_s);
  }
  return f;
}

JetDraw drawJets(const JetScatter& s, std::uint64_t seed, std::uint64_t index) {
  JetDraw d;
  if (s.com_offset_m > 0.0) {
    const auto z = normals<4>(seed, index, DrawFamily::ComOffset);
    d.com_offset_B = s.com_offset_m * Vec3(z[0], z[1], z[2]);
    for (rcs::Jet& jet : d.jets) {
      jet.r_B -= d.com_offset_B;
    }
  }
  if (s.thrust > 0.0) {
    const auto z = normals<rcs::kJets>(seed, index, DrawFamily::JetThrust);
    for (std::size_t j = 0; j < z.size(); ++j) {
      d.responses[j].thrust_scale = std::max(0.0, 1.0 + s.thrust * z[j]);  // no negative thrust
    }
  }
  if (s.misalignment_rad > 0.0) {
    const auto z = normals<3 * rcs::kJets>(seed, index, DrawFamily::JetDirection);
    for (std::size_t j = 0; j < d.jets.size(); ++j) {
      const Vec3 phi = s.misalignment_rad * Vec3(z[3 * j], z[3 * j + 1], z[3 * j + 2]);
      d.jets[j].d_B = (Exp(phi) * d.jets[j].d_B).normalized();
    }
  }
  if (s.valve_delay_max_s > 0.0) {
    SplitMix64 rng = sampleStream(seed, index, DrawFamily::ValveDelay);
    for (JetResponse& r : d.responses) {
      r.delay_s = s.valve_delay_max_s * rng.uniform();
    }
  }
  if (s.min_impulse > 0.0) {
    const auto z = normals<rcs::kJets>(seed, index, DrawFamily::OnTimeError);
    for (std::size_t j = 0; j < z.size(); ++j) {
      d.responses[j].on_error_s = s.min_impulse * kMinImpulseOnTime_s * z[j];
    }
  }
  return d;
}

std::uint64_t SweepDesign::count() const {
  return grid_divisions > 0 ? gridCount(grid_divisions) : random_count;
}

SampleDraw SweepDesign::draw(std::uint64_t index) const {
  const Dispersions& d = dispersions;
  const TargetDraw target =
      grid_divisions > 0 ? gridTarget(grid_divisions, seed, index) : randomTarget(seed, index);
  SampleDraw s;
  s.q_ND = target.q_ND;
  if (d.attitude == AttitudeDraw::Uniform) {
    SplitMix64 rng = sampleStream(seed, index, DrawFamily::InitialAttitude);
    s.initial.q_NB = uniformRotation(rng);
  } else {
    s.initial.q_NB = d.q_NB_0;
  }
  double magnitude = d.rate_rad_s;
  if (d.rate == RateDraw::Ball) {
    SplitMix64 rng = sampleStream(seed, index, DrawFamily::RateMagnitude);
    magnitude *= std::cbrt(rng.uniform());  // P(|ω| <= r) = (r / radius)³
  }
  s.initial.omega_BN_B = magnitude * target.rate_direction_B;
  if (d.inertia.any()) {
    SplitMix64 rng = sampleStream(seed, index, DrawFamily::Inertia);
    s.inertia = drawInertia(inertiaFull(), d.inertia, rng);
  } else {
    s.inertia.J_B = inertiaFull();
    s.inertia.physical = true;
  }
  s.jets = drawJets(d.jets, seed, index);
  return s;
}

}  // namespace acs::sim
