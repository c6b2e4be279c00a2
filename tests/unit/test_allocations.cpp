// Zero heap allocations in the flight library across >= 1e5 component steps
// (fsw/README.md, "Flight rules"), counted at the C allocator so that every path is seen: a
// new-expression, Eigen's dynamic matrices (std::malloc), a C library call. This program
// defines malloc & co. (forwarding to glibc's __libc_* entry points) and every replaceable
// operator new/delete (forwarding to those). Under AddressSanitizer, which owns malloc, its
// allocation hooks count instead.
// A plain executable (no CppUTest): libCppUTest defines operator new/delete itself for its leak
// detector, so replacing them there is a multiple-definition link error.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "acs/component.hpp"
#include "acs/executive.hpp"

namespace {

// Plain counters: this program has one thread.
// Volatile: the compiler knows malloc as a builtin that touches no program memory and would
// otherwise keep a count read before the call (the sanitizer's hooks count inside it).
volatile std::uint64_t g_allocations = 0;
volatile std::uint64_t g_frees = 0;

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer runtime's hooks, called for every allocation and deallocation it serves.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void countAllocation(const volatile void* /*p*/, std::size_t /*n*/) { ++g_allocations; }
void countFree(const volatile void* /*p*/) { ++g_frees; }
void installCounters() { __sanitizer_install_malloc_and_free_hooks(countAllocation, countFree); }
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t count, std::size_t n);
void* __libc_realloc(void* p, std::size_t n);
void* __libc_memalign(std::size_t alignment, std::size_t n);
void* __libc_valloc(std::size_t n);
void* __libc_pvalloc(std::size_t n);
void __libc_free(void* p);

void* malloc(std::size_t n) noexcept {
  ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) noexcept {
  ++g_allocations;
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  ++g_allocations;
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) noexcept {
  ++g_allocations;
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  ++g_allocations;
  return __libc_memalign(alignment, n);
}
void* valloc(std::size_t n) noexcept {
  ++g_allocations;
  return __libc_valloc(n);
}
void* pvalloc(std::size_t n) noexcept {
  ++g_allocations;
  return __libc_pvalloc(n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) noexcept {
  // The contract of POSIX: a power of two multiple of sizeof(void*), else EINVAL.
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) {
    return EINVAL;
  }
  ++g_allocations;
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) {
    return ENOMEM;
  }
  *out = p;
  return 0;
}
void free(void* p) noexcept {
  if (p != nullptr) {
    ++g_frees;
  }
  __libc_free(p);
}
}  // extern "C"

namespace {
void installCounters() {}
}  // namespace
#endif

namespace {

void* allocate(std::size_t size, std::size_t alignment) {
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

// Every replaceable global allocation and deallocation function, on top of the counted ones.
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

// Volatile sinks and pointers: the compiler may not elide these allocations or their frees.
void* volatile g_sink = nullptr;
int* volatile g_int = nullptr;
double* volatile g_array = nullptr;

//! expectCounted(what, call): call() allocates once and the allocation is freed; both counted.
template <typename Call>
void expectCounted(const char* what, Call call) {
  const std::uint64_t allocations = g_allocations;
  const std::uint64_t frees = g_frees;
  call();
  expect(g_allocations > allocations, what);
  expect(g_frees > frees, what);
}

//! The counters see every allocation function a library could reach.
void checkTheCounterWorks() {
  expectCounted("new and delete counted", [] {
    g_int = new int(1);
    delete g_int;
  });
  expectCounted("new[] and delete[] counted", [] {
    g_array = new double[4];
    delete[] g_array;
  });
  expectCounted("malloc and free counted", [] {
    g_sink = std::malloc(24);
    std::free(g_sink);
  });
  expectCounted("calloc counted", [] {
    g_sink = std::calloc(3, 8);
    std::free(g_sink);
  });
  expectCounted("realloc counted", [] {
    g_sink = std::realloc(nullptr, 24);
    std::free(g_sink);
  });
  expectCounted("aligned_alloc counted", [] {
    g_sink = std::aligned_alloc(64, 64);
    std::free(g_sink);
  });
  expectCounted("posix_memalign counted", [] {
    void* p = nullptr;
    expect(posix_memalign(&p, 64, 24) == 0, "posix_memalign succeeds");
    g_sink = p;
    std::free(g_sink);
  });
}

//! A ground command of every kind, good and bad, chosen by the step number.
acs::CommandIn commandFor(std::uint64_t k) {
  acs::CommandIn c;
  c.seq = static_cast<std::uint32_t>(k);
  switch (k % 7) {
    case 0:
      c.opcode = static_cast<std::uint16_t>(acs::Opcode::SlewTo);
      c.args = {0.2, -0.1, 0.4, 0.05, 0.01, 0.0};
      break;
    case 1:
      c.opcode = static_cast<std::uint16_t>(acs::Opcode::SetGains);
      c.args = {4e4, 9e4, 0.0, 0.0, 0.0, 0.0};
      break;
    case 2:
      c.opcode = static_cast<std::uint16_t>(acs::Opcode::SetMode);
      c.args[0] = static_cast<double>(k % 3);
      break;
    case 3:
      c.opcode = static_cast<std::uint16_t>(acs::Opcode::SetTorqueLimit);
      c.args = {2e4, 2e4, 2e4, 0.0, 0.0, 0.0};
      break;
    case 4:
      c.opcode = static_cast<std::uint16_t>(acs::Opcode::ClearCounters);
      break;
    case 5:
      c.opcode = 999;  // unknown
      break;
    default:
      c.opcode = static_cast<std::uint16_t>(acs::Opcode::SetGains);
      c.args[0] = -1.0;  // a bad argument
  }
  return c;
}

//! Steps of a component through the lockstep executive: a tumble with targets, invalid,
//! missing and ignored states, ground commands of every kind and the events they raise,
//! drained each step. Returns the number of finite torques, so the work cannot be optimized
//! away.
std::uint64_t run(acs::ErrorKind kind, std::uint64_t steps) {
  acs::ComponentConfig config{};
  config.controller.error = kind;
  config.reference.kind =
      kind == acs::ErrorKind::Euler ? acs::ReferenceKind::Step : acs::ReferenceKind::Slew;
  acs::AttitudeControlComponent fsw;
  expect(fsw.configure(config) == acs::Status::Ok, "configure");
  acs::LockstepExecutive executive(fsw);
  static acs::EventBatch events;
  std::uint64_t finite = 0;
  std::uint64_t responses = 0;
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
    if (k % 500 == 0 || k % 2003 == 11) {
      executive.onTarget(target);
    }
    if (k % 13 == 0) {
      executive.onCommand(commandFor(k / 13));
    }
    const bool missing = k % 89 == 3 || (k % 5000 >= 100 && k % 5000 < 106);  // and SAFE
    const acs::AttitudeControlComponent::Out out =
        missing ? executive.onMissingSample() : executive.onSample(s);
    finite += out.command.torque_B.allFinite() ? 1 : 0;
    responses += out.response_count;
    fsw.drainEvents(events);
  }
  expect(responses > 0, "commands answered");
  return finite;
}

}  // namespace

int main() {
  installCounters();
  checkTheCounterWorks();
  constexpr std::uint64_t kSteps = 100000;  // per error kind
  const std::uint64_t allocations_before = g_allocations;
  const std::uint64_t frees_before = g_frees;
  const std::uint64_t finite =
      run(acs::ErrorKind::Euler, kSteps) + run(acs::ErrorKind::Manifold, kSteps);
  const std::uint64_t allocations = g_allocations - allocations_before;
  const std::uint64_t frees = g_frees - frees_before;
  expect(finite == 2 * kSteps, "every torque finite");
  expect(allocations == 0, "no allocation across the component steps, commands and events");
  expect(frees == 0, "no free across the component steps");
  std::printf("%llu component steps, %llu heap allocations, %llu frees\n",
              static_cast<unsigned long long>(2 * kSteps),
              static_cast<unsigned long long>(allocations), static_cast<unsigned long long>(frees));
  return g_failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
