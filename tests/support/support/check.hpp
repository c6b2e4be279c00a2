// CppUTest checks of Eigen objects and bounds, with the failing values printed and the
// caller's file and line reported. Include it last (CppUTest's operator new macro breaks
// Eigen), instead of <CppUTest/TestHarness.h>.
//
//   CHECK_CLOSE(expected, actual, tol)         max |e_i - a_i| <= tol (any Eigen shape)
//   CHECK_CLOSE_REL(expected, actual, rel)     max |e_i - a_i| <= rel · |expected|
//   CHECK_ATTITUDE_CLOSE(expected, actual, tol) the same for quaternions, up to their sign
//   CHECK_AT_MOST(value, bound)                value <= bound (a NaN fails)
//   CHECK_AT_LEAST(value, bound)               value >= bound (a NaN fails)
//   BudgetedWorst                              each value of a run within a budget, and the
//                                              worst kept for a regression bound
#pragma once

#include <cstddef>

#include "support/values.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

namespace acs::test {

//! The coefficients: a vector as [a, b, c], a matrix row by row as [a, b; c, d].
template <typename M>
SimpleString describe(const Eigen::MatrixBase<M>& m) {
  const bool vector = m.cols() == 1;
  SimpleString s = "[";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const bool first = r == 0 && c == 0;
      s += StringFromFormat("%s%.17g", first ? "" : (c > 0 || vector ? ", " : "; "), m(r, c));
    }
  }
  return s + "]";
}

inline void failAt(const SimpleString& text, const char* file, std::size_t line) {
  UtestShell::getCurrent()->fail(text.asCharString(), file, line);
}

template <typename A, typename B>
void checkClose(const Eigen::MatrixBase<A>& expected, const Eigen::MatrixBase<B>& actual,
                double tol, const char* what, const char* file, std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  const auto e = expected.eval();
  const auto a = actual.eval();
  const double diff = maxAbsDiff(e, a);
  if (!(diff <= tol)) {
    failAt(
        StringFromFormat("%s: max |expected - actual| = %.3e > %.3e\n\texpected %s\n\tactual   %s",
                         what, diff, tol, describe(e).asCharString(), describe(a).asCharString()),
        file, line);
  }
}

template <typename A, typename B>
void checkCloseRel(const Eigen::MatrixBase<A>& expected, const Eigen::MatrixBase<B>& actual,
                   double rel, const char* what, const char* file, std::size_t line) {
  const auto e = expected.eval();
  checkClose(e, actual, rel * e.norm(), what, file, line);
}

inline void checkAttitudeClose(const Quat& expected, const Quat& actual, double tol,
                               const char* what, const char* file, std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  const double diff = attitudeDiff(expected, actual);
  if (!(diff <= tol)) {
    failAt(StringFromFormat("%s: attitudes differ by %.3e > %.3e in a component (either sign)"
                            "\n\texpected %s\n\tactual   %s",
                            what, diff, tol, describe(expected.coeffs()).asCharString(),
                            describe(actual.coeffs()).asCharString()),
           file, line);
  }
}

//! value <= bound when at_most, value >= bound otherwise; a NaN fails either way.
inline void checkBound(double value, double bound, bool at_most, const char* what, const char* file,
                       std::size_t line) {
  UtestShell::getCurrent()->countCheck();
  if (!(at_most ? value <= bound : value >= bound)) {
    failAt(StringFromFormat("%s: %.6e is not %s %.6e", what, value, at_most ? "<=" : ">=", bound),
           file, line);
  }
}

//! The worst of an error over a run: each value added is checked against the budget (at the
//! caller's line), the worst is kept for CHECK_AT_MOST(w.worst(), regression_bound).
class BudgetedWorst {
 public:
  BudgetedWorst(const char* what, double budget) : what_(what), budget_(budget) {}
  void add(double value, const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
    checkBound(value, budget_, true, what_, file, static_cast<std::size_t>(line));
    worst_ = std::fmax(worst_, value);
  }
  double worst() const { return worst_; }

 private:
  const char* what_;
  double budget_;
  double worst_ = 0.0;
};

}  // namespace acs::test

#define CHECK_CLOSE(expected, actual, tol) \
  acs::test::checkClose((expected), (actual), (tol), #actual " vs " #expected, __FILE__, __LINE__)
#define CHECK_CLOSE_REL(expected, actual, rel)                                              \
  acs::test::checkCloseRel((expected), (actual), (rel), #actual " vs " #expected, __FILE__, \
                           __LINE__)
#define CHECK_ATTITUDE_CLOSE(expected, actual, tol)                                              \
  acs::test::checkAttitudeClose((expected), (actual), (tol), #actual " vs " #expected, __FILE__, \
                                __LINE__)
#define CHECK_AT_MOST(value, bound) \
  acs::test::checkBound((value), (bound), true, #value " <= " #bound, __FILE__, __LINE__)
#define CHECK_AT_LEAST(value, bound) \
  acs::test::checkBound((value), (bound), false, #value " >= " #bound, __FILE__, __LINE__)
