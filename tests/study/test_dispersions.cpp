// The sweep's dispersions: every drawn inertia physical (checked with closed-form eigenvalues,
// not the solver the draw used), the scatter's sample statistics against the requested 1σ,
// the bounded redraw, the initial attitude and rate distributions, and each quantity's draws
// depending on (seed, sample) alone.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Eigenvalues>

#include "acs/mass_properties.hpp"
#include "acs/rcs.hpp"
#include "acs/sim/dispersions.hpp"
#include "acs/so3.hpp"

// CppUTest last: its operator-new macro breaks Eigen and the standard headers.
// clang-format off
#include <CppUTest/TestHarness.h>
// clang-format on

using namespace acs;
using sim::SplitMix64;

namespace {

constexpr std::size_t kDraws = 20000;

// Eigenvalues of a symmetric 3×3 matrix, ascending, by the trigonometric closed form of the
// characteristic cubic (Smith 1961): independent of Eigen's iterative solver.
Vec3 closedFormEigenvalues(const Mat3& A) {
  const double p1 = A(0, 1) * A(0, 1) + A(0, 2) * A(0, 2) + A(1, 2) * A(1, 2);
  const double q = A.trace() / 3.0;
  const double p2 = (A(0, 0) - q) * (A(0, 0) - q) + (A(1, 1) - q) * (A(1, 1) - q) +
                    (A(2, 2) - q) * (A(2, 2) - q) + 2.0 * p1;
  const double p = std::sqrt(p2 / 6.0);
  const Mat3 B = (A - q * Mat3::Identity()) / p;
  const double phi = std::acos(std::clamp(B.determinant() / 2.0, -1.0, 1.0)) / 3.0;
  const double largest = q + 2.0 * p * std::cos(phi);
  const double smallest = q + 2.0 * p * std::cos(phi + 2.0 * kPi / 3.0);
  return Vec3(smallest, 3.0 * q - largest - smallest, largest);
}

struct Moments {
  double mean = 0.0;
  double sd = 0.0;
};

Moments momentsOf(const std::vector<double>& x) {
  Moments m;
  for (double v : x) {
    m.mean += v / static_cast<double>(x.size());
  }
  for (double v : x) {
    m.sd += (v - m.mean) * (v - m.mean) / static_cast<double>(x.size() - 1);
  }
  m.sd = std::sqrt(m.sd);
  return m;
}

// A sample of n normals N(0, σ²): the mean has standard error σ/√n and the sample standard
// deviation σ/√(2(n − 1)) (its normal approximation, good at n = 20000). Four standard errors
// leave a false failure at about 6e-5 per check; the fixed seed makes the test reproducible.
void checkNormalScatter(const std::vector<double>& x, double sigma, const char* what) {
  const Moments m = momentsOf(x);
  const double n = static_cast<double>(x.size());
  CHECK_TEXT(std::fabs(m.mean) < 4.0 * sigma / std::sqrt(n), what);
  CHECK_TEXT(std::fabs(m.sd - sigma) < 4.0 * sigma / std::sqrt(2.0 * (n - 1.0)), what);
}

// Independent draws: their sample correlation has standard error 1/√n; four of them again.
void checkUncorrelated(const std::vector<double>& x, const std::vector<double>& y,
                       const char* what) {
  const Moments mx = momentsOf(x);
  const Moments my = momentsOf(y);
  double r = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    r += (x[i] - mx.mean) * (y[i] - my.mean) / (mx.sd * my.sd * static_cast<double>(x.size() - 1));
  }
  CHECK_TEXT(std::fabs(r) < 4.0 / std::sqrt(static_cast<double>(x.size())), what);
}

std::vector<Mat3> draws(const sim::InertiaScatter& scatter, std::uint64_t seed) {
  std::vector<Mat3> out;
  for (std::size_t i = 0; i < kDraws; ++i) {
    SplitMix64 rng = sim::sampleStream(seed, i, sim::DrawFamily::Inertia);
    const sim::InertiaDraw d = sim::drawInertia(inertiaFull(), scatter, rng);
    CHECK(d.physical);
    out.push_back(d.J_B);
  }
  return out;
}

}  // namespace

TEST_GROUP(Dispersions){};

TEST(Dispersions, PhysicalMeansSymmetricPositiveAndTriangle) {
  CHECK(sim::physicalInertia(inertiaFull()));
  CHECK(sim::physicalInertia(Vec3(1.0, 1.0, 2.0).asDiagonal()));  // a flat plate: λ₁ + λ₂ = λ₃
  CHECK_FALSE(sim::physicalInertia(Vec3(1.0, 1.0, 2.1).asDiagonal()));
  CHECK_FALSE(sim::physicalInertia(Vec3(-1.0, 3.0, 3.0).asDiagonal()));
  Mat3 lopsided = inertiaFull();
  lopsided(0, 1) += 1e-9;  // no longer symmetric
  CHECK_FALSE(sim::physicalInertia(lopsided));
  // Positive diagonal, but the products make it indefinite: eigenvalues 3 ± 4 and 1.
  Mat3 indefinite;
  indefinite << 3, 4, 0, 4, 3, 0, 0, 0, 1;
  CHECK_FALSE(sim::physicalInertia(indefinite));
}

TEST(Dispersions, EveryDrawAtTheLargestScatterIsPhysical) {
  const sim::InertiaScatter largest{0.3, 1.0, 10.0 * kRadPerDeg};  // acs-sweep's upper bounds
  constexpr std::size_t kMany = 100000;
  std::size_t redrawn = 0;
  for (std::size_t i = 0; i < kMany; ++i) {
    SplitMix64 rng = sim::sampleStream(3, i, sim::DrawFamily::Inertia);
    const sim::InertiaDraw d = sim::drawInertia(inertiaFull(), largest, rng);
    CHECK(d.physical);
    CHECK(d.J_B == d.J_B.transpose());
    const Vec3 l = closedFormEigenvalues(d.J_B);
    // The closed form rounds differently from the draw's solver: 1e-9 of the trace covers it.
    const double slack = 1e-9 * d.J_B.trace();
    CHECK(l(0) > 0.0);
    CHECK(l(0) + l(1) >= l(2) - slack);
    redrawn += d.redraws > 0 ? 1 : 0;
  }
  // The rejection is exercised: at this scatter about a third of the draws fail the triangle.
  CHECK(redrawn > kMany / 10);
}

TEST(Dispersions, RedrawingIsBounded) {
  // Without scatter an unphysical nominal is drawn again and again: the loop gives up.
  SplitMix64 rng(1);
  const sim::InertiaDraw d =
      sim::drawInertia(Vec3(1.0, 1.0, 3.0).asDiagonal(), sim::InertiaScatter{0.0, 0.0, 1e-12}, rng);
  CHECK_FALSE(d.physical);
  LONGS_EQUAL(sim::kMaxInertiaDraws, d.redraws);
}

TEST(Dispersions, MomentScatterHasTheRequestedSigma) {
  const double sigma = 0.05;  // unphysical draws are ~2e-6 of these: no visible truncation
  const std::vector<Mat3> J = draws(sim::InertiaScatter{sigma, 0.0, 0.0}, 11);
  const Mat3 J0 = inertiaFull();
  std::vector<double> rel[3];
  for (int a = 0; a < 3; ++a) {
    for (const Mat3& j : J) {
      rel[a].push_back(j(a, a) / J0(a, a) - 1.0);
      CHECK(j(0, 1) == J0(0, 1) && j(0, 2) == J0(0, 2) && j(1, 2) == J0(1, 2));
    }
    checkNormalScatter(rel[a], sigma, "moment");
  }
  checkUncorrelated(rel[0], rel[1], "moments xx, yy");
  checkUncorrelated(rel[0], rel[2], "moments xx, zz");
  checkUncorrelated(rel[1], rel[2], "moments yy, zz");
}

TEST(Dispersions, ProductScatterHasTheRequestedSigma) {
  const double sigma = 0.2;
  const std::vector<Mat3> J = draws(sim::InertiaScatter{0.0, sigma, 0.0}, 12);
  const Mat3 J0 = inertiaFull();
  std::vector<double> rel[3];
  int p = 0;
  for (const auto& [a, b] : {std::pair{0, 1}, {0, 2}, {1, 2}}) {
    for (const Mat3& j : J) {
      rel[p].push_back(j(a, b) / J0(a, b) - 1.0);
      CHECK(j.diagonal() == J0.diagonal());
    }
    checkNormalScatter(rel[p++], sigma, "product");
  }
  checkUncorrelated(rel[0], rel[1], "products xy, xz");
  checkUncorrelated(rel[0], rel[2], "products xy, yz");
  checkUncorrelated(rel[1], rel[2], "products xz, yz");
}

TEST(Dispersions, AxisMisalignmentHasTheRequestedSigma) {
  // J = R J₀ Rᵀ: the principal axes turn by R, so R is recovered from the two eigenbases (the
  // moments are distinct) and its rotation vector should be N(0, σ²) per axis.
  const double sigma = 2.0 * kRadPerDeg;
  const std::vector<Mat3> J = draws(sim::InertiaScatter{0.0, 0.0, sigma}, 13);
  const Mat3 V0 = Eigen::SelfAdjointEigenSolver<Mat3>(inertiaFull()).eigenvectors();
  std::vector<double> component[3];
  for (const Mat3& j : J) {
    Mat3 V = Eigen::SelfAdjointEigenSolver<Mat3>(j).eigenvectors();
    for (int c = 0; c < 3; ++c) {  // an eigenvector's sign is arbitrary: take the near one
      if (V.col(c).dot(V0.col(c)) < 0.0) {
        V.col(c) = -V.col(c);
      }
    }
    const Vec3 delta = Log(Quat(Mat3(V * V0.transpose())));
    DOUBLES_EQUAL(inertiaFull().trace(), j.trace(), 1e-9 * j.trace());  // a rotation keeps it
    for (int c = 0; c < 3; ++c) {
      component[c].push_back(delta(c));
    }
  }
  for (const std::vector<double>& c : component) {
    checkNormalScatter(c, sigma, "axis");
  }
  checkUncorrelated(component[0], component[1], "axes x, y");
  checkUncorrelated(component[1], component[2], "axes y, z");
}

TEST(Dispersions, UniformInitialAttitudeIsHaar) {
  sim::SweepDesign design;
  design.random_count = kDraws;
  design.dispersions.attitude = sim::AttitudeDraw::Uniform;
  std::vector<double> angles;
  for (std::uint64_t i = 0; i < kDraws; ++i) {
    angles.push_back(angleBetween(design.draw(i).initial.q_NB, Quat::Identity()));
  }
  std::sort(angles.begin(), angles.end());
  double d = 0.0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double f = (angles[i] - std::sin(angles[i])) / kPi;  // Haar CDF of the angle
    d = std::max({d, static_cast<double>(i + 1) / kDraws - f, f - static_cast<double>(i) / kDraws});
  }
  CHECK(d < 1.95 / std::sqrt(static_cast<double>(kDraws)));  // KS at the 0.1 % level
}

TEST(Dispersions, BallRateIsUniformInTheBall) {
  // Uniform in the ball of radius r: (|ω|/r)³ is uniform on [0, 1], the direction on the sphere.
  sim::SweepDesign design;
  design.random_count = kDraws;
  design.dispersions.rate = sim::RateDraw::Ball;
  design.dispersions.rate_rad_s = 0.1;
  std::vector<double> cubes;
  Vec3 mean = Vec3::Zero();
  for (std::uint64_t i = 0; i < kDraws; ++i) {
    const Vec3 w = design.draw(i).initial.omega_BN_B;
    CHECK(w.norm() <= 0.1);
    cubes.push_back(std::pow(w.norm() / 0.1, 3));
    mean += w / kDraws;
  }
  std::sort(cubes.begin(), cubes.end());
  double d = 0.0;
  for (std::size_t i = 0; i < cubes.size(); ++i) {
    d = std::max({d, static_cast<double>(i + 1) / kDraws - cubes[i],
                  cubes[i] - static_cast<double>(i) / kDraws});
  }
  CHECK(d < 1.95 / std::sqrt(static_cast<double>(kDraws)));
  // Each component of ω has sd r/√5 (E|ω|² = 3r²/5): 4 standard errors of the mean vector.
  CHECK(mean.norm() < 4.0 * std::sqrt(3.0) * 0.1 / std::sqrt(5.0 * kDraws));
}

TEST(Dispersions, EachQuantityHasItsOwnStream) {
  sim::SweepDesign plain;
  plain.seed = 21;
  plain.random_count = 100;
  plain.dispersions.rate_rad_s = 0.02;
  sim::SweepDesign dispersed = plain;
  dispersed.dispersions.inertia = sim::InertiaScatter{0.1, 0.1, 0.01};
  dispersed.dispersions.attitude = sim::AttitudeDraw::Uniform;
  sim::SweepDesign inertiaOnly = plain;
  inertiaOnly.dispersions.inertia = dispersed.dispersions.inertia;
  for (std::uint64_t i = 0; i < 100; ++i) {
    const sim::SampleDraw a = plain.draw(i);
    const sim::SampleDraw b = dispersed.draw(i);
    const sim::SampleDraw c = inertiaOnly.draw(i);
    // Dispersing more quantities moves neither the target nor the rate, nor the inertia.
    CHECK(a.q_ND.coeffs() == b.q_ND.coeffs());
    CHECK(a.initial.omega_BN_B == b.initial.omega_BN_B);
    CHECK(b.inertia.J_B == c.inertia.J_B);
    CHECK(a.inertia.J_B == inertiaFull());
    CHECK(a.initial.q_NB.coeffs() == Quat::Identity().coeffs());
    CHECK(b.initial.q_NB.coeffs() != b.q_ND.coeffs());
  }
  // Streams differ between samples, families and seeds.
  const auto first = [](std::uint64_t seed, std::uint64_t i, sim::DrawFamily f) {
    return sim::sampleStream(seed, i, f).next();
  };
  CHECK(first(1, 0, sim::DrawFamily::Inertia) != first(1, 1, sim::DrawFamily::Inertia));
  CHECK(first(1, 0, sim::DrawFamily::Inertia) != first(1, 0, sim::DrawFamily::InitialAttitude));
  CHECK(first(1, 0, sim::DrawFamily::Inertia) != first(2, 0, sim::DrawFamily::Inertia));
}

// A drawn failure is the three uniforms of its own stream read as sim/README.md says; p = 0
// never fails, p = 1 always; the jets come out uniform (16 cells, a chi-square bound) and the
// times inside the slew; a fixed failure stands where its kind is not drawn.
TEST(Dispersions, FailuresAreDrawnFromTheirOwnStreams) {
  sim::FailureDesign design;
  design.fixed.off = sim::JetFailure{3, 7.0};
  design.on_probability = 0.5;
  constexpr double kSlew = 250.0;
  std::vector<int> count(16, 0);
  int failed = 0;
  for (std::uint64_t i = 0; i < kDraws; ++i) {
    const sim::JetFailures f = sim::drawFailures(design, 11, i, kSlew);
    CHECK(f.off.has_value() && f.off->jet == 3 && f.off->from_s == 7.0);
    SplitMix64 rng = sim::sampleStream(11, i, sim::DrawFamily::FailOn);
    const double u0 = rng.uniform();
    const double u1 = rng.uniform();
    const double u2 = rng.uniform();
    CHECK(f.on.has_value() == (u0 < 0.5));
    if (f.on) {
      LONGS_EQUAL(static_cast<int>(std::floor(16.0 * u1)), f.on->jet);
      DOUBLES_EQUAL(u2 * kSlew, f.on->from_s, 0.0);
      CHECK(f.on->from_s >= 0.0 && f.on->from_s < kSlew);
      ++count[static_cast<std::size_t>(f.on->jet)];
      ++failed;
    }
  }
  DOUBLES_EQUAL(0.5, static_cast<double>(failed) / kDraws, 0.02);  // 5.7σ
  double chi2 = 0.0;
  const double expected = failed / 16.0;
  for (int c : count) {
    chi2 += (c - expected) * (c - expected) / expected;
  }
  CHECK(chi2 < 45.0);  // 15 degrees of freedom: P(χ² > 45) ≈ 7e-5
  design.off_probability = 1.0;
  design.on_probability = 0.0;
  for (std::uint64_t i = 0; i < 100; ++i) {
    const sim::JetFailures f = sim::drawFailures(design, 11, i, kSlew);
    CHECK(f.off.has_value() && !f.on.has_value());
  }
  CHECK_FALSE(sim::drawFailures(sim::FailureDesign{}, 11, 0, kSlew).any());
}

TEST(Dispersions, PlainSweepsListNoDrawnColumns) {
  sim::Dispersions d;
  d.rate_rad_s = 0.1;  // a plain sweep may start spinning at a fixed magnitude
  CHECK_FALSE(d.beyondTargets());
  d.rate = sim::RateDraw::Ball;
  CHECK(d.beyondTargets());
  sim::Dispersions turned;
  turned.q_NB_0 = Exp(Vec3(0.0, 0.0, 0.1));
  CHECK(turned.beyondTargets());
  sim::Dispersions inertia;
  inertia.inertia.axis_rad = 1e-3;
  CHECK(inertia.beyondTargets());
}

// The csm vehicle's jets: each quantity's sample statistics against its requested scatter, over
// 2000 samples × 16 jets (n = 32 000 pooled draws; 2000 for the centre of mass components).
TEST(Dispersions, JetScatterHasTheRequestedDistributions) {
  constexpr std::uint64_t kSamples = 2000;
  const sim::JetScatter s{0.1, 0.05, 1.0 * kRadPerDeg, 0.004, 0.2};
  const rcs::JetTable nominal = rcs::nominalJets();
  std::vector<double> com[3], thrust, deflection[2], delay, error, thrust_a1, thrust_a2, error_a1;
  for (std::uint64_t i = 0; i < kSamples; ++i) {
    const sim::JetDraw d = sim::drawJets(s, 5, i);
    for (int c = 0; c < 3; ++c) {
      com[c].push_back(d.com_offset_B(c));
    }
    for (std::size_t j = 0; j < nominal.size(); ++j) {
      const sim::JetResponse& r = d.responses[j];
      CHECK(d.jets[j].r_B == nominal[j].r_B - d.com_offset_B);
      thrust.push_back(r.thrust_scale - 1.0);
      // d ≈ d₀ + φ × d₀: its components across d₀ are φ's across it, N(0, σ²) each.
      const Vec3& d0 = nominal[j].d_B;
      const Vec3 e1 = d0.unitOrthogonal();
      const Vec3 e2 = d0.cross(e1);
      DOUBLES_EQUAL(1.0, d.jets[j].d_B.norm(), 1e-15);
      deflection[0].push_back(d.jets[j].d_B.dot(e1));
      deflection[1].push_back(d.jets[j].d_B.dot(e2));
      CHECK(r.delay_s >= 0.0 && r.delay_s < s.valve_delay_max_s);
      delay.push_back(r.delay_s);
      error.push_back(r.on_error_s);
    }
    thrust_a1.push_back(d.responses[0].thrust_scale);
    thrust_a2.push_back(d.responses[1].thrust_scale);
    error_a1.push_back(d.responses[0].on_error_s);
  }
  for (const std::vector<double>& c : com) {
    checkNormalScatter(c, 0.1, "centre of mass");
  }
  checkNormalScatter(thrust, 0.05, "thrust");
  checkNormalScatter(deflection[0], s.misalignment_rad, "direction across");
  checkNormalScatter(deflection[1], s.misalignment_rad, "direction across, other axis");
  checkNormalScatter(error, 0.2 * 0.014, "on-time error");
  checkUncorrelated(thrust_a1, thrust_a2, "thrust of A1, A2");
  checkUncorrelated(com[0], com[1], "centre of mass x, y");
  checkUncorrelated(com[0], thrust_a1, "centre of mass x, thrust of A1: two streams");
  checkUncorrelated(thrust_a1, error_a1, "thrust and on-time error of A1: two streams");
  // Uniform on [0, D): mean D/2 with standard error D/√(12 n), and a KS distance.
  const Moments m = momentsOf(delay);
  const double n = static_cast<double>(delay.size());
  CHECK(std::fabs(m.mean - 0.002) < 4.0 * 0.004 / std::sqrt(12.0 * n));
  std::sort(delay.begin(), delay.end());
  double ks = 0.0;
  for (std::size_t i = 0; i < delay.size(); ++i) {
    const double f = delay[i] / 0.004;
    ks = std::max({ks, static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n});
  }
  CHECK(ks < 1.95 / std::sqrt(n));  // KS at the 0.1 % level
}

// Dispersing one of the jets' quantities never moves another's draws, nor the target, rate
// or inertia; at zero scatter the jets are the nominal table and responses, to the bit.
TEST(Dispersions, EachJetQuantityHasItsOwnStream) {
  const sim::JetScatter all{0.1, 0.05, 0.02, 0.004, 0.2};
  const sim::JetScatter only[] = {{0.1, 0, 0, 0, 0},
                                  {0, 0.05, 0, 0, 0},
                                  {0, 0, 0.02, 0, 0},
                                  {0, 0, 0, 0.004, 0},
                                  {0, 0, 0, 0, 0.2}};
  const rcs::JetTable nominal = rcs::nominalJets();
  for (std::uint64_t i = 0; i < 50; ++i) {
    const sim::JetDraw a = sim::drawJets(all, 9, i);
    const sim::JetDraw com = sim::drawJets(only[0], 9, i);
    const sim::JetDraw thrust = sim::drawJets(only[1], 9, i);
    const sim::JetDraw direction = sim::drawJets(only[2], 9, i);
    const sim::JetDraw delay = sim::drawJets(only[3], 9, i);
    const sim::JetDraw error = sim::drawJets(only[4], 9, i);
    const sim::JetDraw none = sim::drawJets(sim::JetScatter{}, 9, i);
    CHECK(a.com_offset_B == com.com_offset_B);
    CHECK(none.com_offset_B == Vec3::Zero());
    for (std::size_t j = 0; j < nominal.size(); ++j) {
      CHECK(a.jets[j].r_B == com.jets[j].r_B);
      CHECK(a.jets[j].d_B == direction.jets[j].d_B);
      CHECK(com.jets[j].d_B == nominal[j].d_B && direction.jets[j].r_B == nominal[j].r_B);
      CHECK(a.responses[j].thrust_scale == thrust.responses[j].thrust_scale);
      CHECK(a.responses[j].delay_s == delay.responses[j].delay_s);
      CHECK(a.responses[j].on_error_s == error.responses[j].on_error_s);
      CHECK(thrust.responses[j].delay_s == 0.0 && thrust.responses[j].on_error_s == 0.0);
      CHECK(delay.responses[j].thrust_scale == 1.0 && error.responses[j].delay_s == 0.0);
      CHECK(none.jets[j].r_B == nominal[j].r_B && none.jets[j].d_B == nominal[j].d_B);
      CHECK(none.responses[j].thrust_scale == 1.0 && none.responses[j].delay_s == 0.0 &&
            none.responses[j].on_error_s == 0.0);
    }
  }
  sim::SweepDesign plain;
  plain.seed = 4;
  plain.random_count = 20;
  plain.dispersions.inertia = sim::InertiaScatter{0.05, 0.05, 0.01};
  sim::SweepDesign jets = plain;
  jets.dispersions.jets = all;
  for (std::uint64_t i = 0; i < 20; ++i) {
    const sim::SampleDraw p = plain.draw(i);
    const sim::SampleDraw q = jets.draw(i);
    CHECK(p.q_ND.coeffs() == q.q_ND.coeffs() && p.inertia.J_B == q.inertia.J_B);
    CHECK(q.jets.com_offset_B == sim::drawJets(all, 4, i).com_offset_B);
  }
  // The families' numbers are fixed (sim/README.md, "Random streams").
  LONGS_EQUAL(6, static_cast<int>(sim::DrawFamily::ComOffset));
  LONGS_EQUAL(7, static_cast<int>(sim::DrawFamily::JetThrust));
  LONGS_EQUAL(8, static_cast<int>(sim::DrawFamily::JetDirection));
  LONGS_EQUAL(9, static_cast<int>(sim::DrawFamily::ValveDelay));
  LONGS_EQUAL(10, static_cast<int>(sim::DrawFamily::OnTimeError));
}

// Golden values, on purpose: they pin the derivation of the per-sample streams, which must
// never change (every published sweep row depends on it). Computed apart from this code, by
// SplitMix64's definition: mix64(mix64(mix64(seed) + i) + f), then its first draw.
TEST(Dispersions, SampleStreamDerivationIsFixed) {
  UNSIGNED_LONGLONGS_EQUAL(0x9cb29f3a556de73dULL,
                           sim::sampleStream(1, 9078, sim::DrawFamily::Inertia).next());
  UNSIGNED_LONGLONGS_EQUAL(0x0692be0ce9cfb5d8ULL,
                           sim::sampleStream(1, 9078, sim::DrawFamily::InitialAttitude).next());
  UNSIGNED_LONGLONGS_EQUAL(0xd0bb866aae328182ULL,
                           sim::sampleStream(0, 0, sim::DrawFamily::RateMagnitude).next());
  UNSIGNED_LONGLONGS_EQUAL(
      0x30fa8f831a1be798ULL,
      sim::sampleStream(0xFFFFFFFFFFFFFFFFULL, 12345, sim::DrawFamily::Inertia).next());
}
