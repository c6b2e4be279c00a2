// SPEC §10: zero heap allocations in the FSW library across >= 1e5 component steps, counted by
// replacing the global allocation functions of this program.
// A plain executable (no CppUTest): libCppUTest defines operator new/delete itself for its leak
// detector, so replacing them there is a multiple-definition link error.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "acs/component.hpp"

namespace {

std::uint64_t g_allocations = 0;

void* allocate(std::size_t size, std::size_t alignment) {
  ++g_allocations;
  void* p = nullptr;
  const std::size_t a = alignment < sizeof(void*) ? sizeof(void*) : alignment;
  return posix_memalign(&p, a, size == 0 ? 1 : size) == 0 ? p : nullptr;
}

void* allocateOrThrow(std::size_t size, std::size_t alignment) {
  void* p = allocate(size, alignment);
  if (p == nullptr) {
    throw std::bad_alloc();
  }
  return p;
}

constexpr std::size_t kDefault = __STDCPP_DEFAULT_NEW_ALIGNMENT__;

}  // namespace

// Every replaceable global allocation and deallocation function.
void* operator new(std::size_t n) { return allocateOrThrow(n, kDefault); }
void* operator new[](std::size_t n) { return allocateOrThrow(n, kDefault); }
void* operator new(std::size_t n, std::align_val_t a) {
  return allocateOrThrow(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocateOrThrow(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, kDefault); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n, kDefault);
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

using acs::Quat;
using acs::Vec3;

int g_failures = 0;

void expect(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "FAIL: %s\n", what);
    ++g_failures;
  }
}

// The volatile sinks keep the compiler from eliding these allocations.
int* volatile g_int = nullptr;
double* volatile g_array = nullptr;

//! The counter sees a plain and an array new-expression.
void checkTheCounterWorks() {
  const std::uint64_t before = g_allocations;
  g_int = new int(1);
  g_array = new double[4];
  expect(g_allocations == before + 2, "the counter counts new and new[]");
  delete g_int;
  delete[] g_array;
}

//! Steps of a component: a tumble with targets, invalid, missing and ignored states mixed in.
//! Returns the number of finite torques, so the work cannot be optimized away.
std::uint64_t run(acs::ErrorKind kind, std::uint64_t steps) {
  acs::ComponentConfig config{};
  config.controller.error = kind;
  config.reference.kind =
      kind == acs::ErrorKind::Euler ? acs::ReferenceKind::Step : acs::ReferenceKind::Slew;
  acs::AttitudeControlComponent fsw;
  expect(fsw.configure(config) == acs::Status::Ok, "configure");
  std::uint64_t finite = 0;
  for (std::uint64_t k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) / 50.0;
    acs::StateIn s;
    s.step = k % 997 == 5 ? k - 3 : k;  // now and then an old step: ignored
    s.t_s = t;
    s.q_NB = Quat(Eigen::AngleAxisd(0.3 * t, Vec3(std::sin(t), 1.0, 0.5).normalized()));
    s.omega_BN_B = Vec3(0.1 * std::cos(t), 0.05, -0.02);
    if (k % 101 == 7) {
      s.omega_BN_B.y() = NAN;  // invalid
    }
    acs::TargetIn target;
    target.q_ND =
        Quat(Eigen::AngleAxisd(1.0 + 1e-3 * static_cast<double>(k % 1000), Vec3::UnitZ()));
    if (k % 2003 == 11) {
      target.q_ND.coeffs().setZero();  // rejected
    }
    const bool send_target = k % 500 == 0 || k % 2003 == 11;
    const bool missing = k % 89 == 3 || (k % 5000 >= 100 && k % 5000 < 106);  // and SAFE
    const acs::AttitudeControlComponent::Out out =
        fsw.step(missing ? nullptr : &s, send_target ? &target : nullptr);
    finite += out.command.torque_B.allFinite() ? 1 : 0;
  }
  return finite;
}

}  // namespace

int main() {
  checkTheCounterWorks();
  constexpr std::uint64_t kSteps = 100000;  // per error kind
  const std::uint64_t before = g_allocations;
  const std::uint64_t finite =
      run(acs::ErrorKind::Euler, kSteps) + run(acs::ErrorKind::Manifold, kSteps);
  const std::uint64_t allocations = g_allocations - before;
  expect(finite == 2 * kSteps, "every torque finite");
  expect(allocations == 0, "no allocation across the component steps");
  std::printf("%llu component steps, %llu heap allocations\n",
              static_cast<unsigned long long>(2 * kSteps),
              static_cast<unsigned long long>(allocations));
  return g_failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
