// The Eigen assertion hook of fsw/include/acs/eigen.hpp, which no other suite reaches. A failed
// assertion must trap (no stdio, no heap, no return), so it runs in a forked child; the child
// turns the trap into an exit code, after writing its coverage counters when the build has
// them (preset coverage).
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <cstdlib>

#include "acs/eigen.hpp"  // first: it defines eigen_assert before Eigen is included

#include "support/check.hpp"  // last: it includes CppUTest

#ifdef ACS_HAVE_GCOV             // preset coverage: libgcov's reset and flush
extern "C" void __gcov_reset();  // NOLINT(bugprone-reserved-identifier)
extern "C" void __gcov_dump();   // NOLINT(bugprone-reserved-identifier)
#endif

namespace {

constexpr int kTrapped = 42;

void resetCoverageCounters() {
#ifdef ACS_HAVE_GCOV
  __gcov_reset();
#endif
}

void writeCoverageCounters() {
#ifdef ACS_HAVE_GCOV
  __gcov_dump();
#endif
}

void onTrap(int /*signal*/) {
  writeCoverageCounters();
  _exit(kTrapped);
}

//! Runs body in a child process; true when the child died by a trap (SIGILL or SIGTRAP).
template <class Body>
bool trapsInChild(Body body) {
  const pid_t pid = fork();
  if (pid == 0) {
    resetCoverageCounters();  // the child writes only its own counts, not the parent's again
    struct sigaction action {};
    action.sa_handler = onTrap;
    sigaction(SIGILL, &action, nullptr);
    sigaction(SIGTRAP, &action, nullptr);
    body();
    _exit(0);  // not reached when body traps
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) {
    return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == kTrapped;
}

volatile int g_index = 3;  // out of range for a Vec3; volatile so it is not folded

}  // namespace

TEST_GROUP(EigenAssert){};

TEST(EigenAssert, TheEigenAssertionHookTraps) {
  CHECK(trapsInChild([] { acs::onEigenAssertFailure(); }));
}

#ifndef NDEBUG
// With assertions on (Debug, asan, coverage presets), a failing Eigen assertion reaches the hook.
TEST(EigenAssert, AFailedEigenAssertionTraps) {
  CHECK(trapsInChild([] {
    acs::Vec3 v = acs::Vec3::Zero();
    v(g_index) = 1.0;
  }));
}
#endif

TEST(EigenAssert, AChildThatDoesNotTrapIsNoTrap) {
  CHECK_FALSE(trapsInChild([] {}));
}
