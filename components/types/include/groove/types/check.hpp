#pragma once
// Debug-build checks of the preconditions of a public entry point (argument sizes, ids, finite
// inputs), in the manner of Drake's DRAKE_ASSERT and Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE:
// a caller's bug, found where it is made instead of as a wrong torque or an out-of-bounds read
// three calls later. On when NDEBUG is not defined (the fuzz build, build-debugchecks, any Debug or
// RelWithDebInfo build without -DNDEBUG); compiled out, arguments unevaluated, when it is (Release,
// the default build, and make test-asan, whose flags define NDEBUG): the per-tick path then costs
// nothing and behaves exactly as without the checks.
//
// A failed check is an internal invariant (tier 2 of the error handling in shared/STYLE.md): it
// prints what failed and aborts; it never throws.
//   GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
//     groove: rnea: q.size() = 18, expected model.nq() = 19 (components/model/src/rnea.cpp:80)
//   GROOVE_CHECK_ARGUMENT(frame >= 0 && frame < n, "frame id");
//     groove: frame_pose: frame id: frame >= 0 && frame < n does not hold (...)

#include <cstdio>
#include <cstdlib>

namespace groove::detail {

[[noreturn]] [[gnu::cold]] inline void argument_size_failed(const char* function, const char* argument,
                                                            long long size, const char* expected_name,
                                                            long long expected, const char* file, int line) {
  std::fprintf(stderr, "groove: %s: %s = %lld, expected %s = %lld (%s:%d)\n", function, argument, size,
               expected_name, expected, file, line);
  std::fflush(stderr);
  std::abort();
}

[[noreturn]] [[gnu::cold]] inline void argument_failed(const char* function, const char* what, const char* condition,
                                                       const char* file, int line) {
  std::fprintf(stderr, "groove: %s: %s: %s does not hold (%s:%d)\n", function, what, condition, file, line);
  std::fflush(stderr);
  std::abort();
}

}  // namespace groove::detail

#ifdef NDEBUG
#define GROOVE_CHECK_ARGUMENT_SIZE(size, expected) static_cast<void>(0)
#define GROOVE_CHECK_ARGUMENT(condition, what) static_cast<void>(0)
#else
#define GROOVE_CHECK_ARGUMENT_SIZE(size, expected)                                                              \
  do {                                                                                                          \
    const long long groove_size_ = static_cast<long long>(size);                                                \
    const long long groove_expected_ = static_cast<long long>(expected);                                        \
    if (groove_size_ != groove_expected_) {                                                                     \
      ::groove::detail::argument_size_failed(__func__, #size, groove_size_, #expected, groove_expected_, __FILE__, \
                                             __LINE__);                                                         \
    }                                                                                                           \
  } while (false)
#define GROOVE_CHECK_ARGUMENT(condition, what)                                                \
  do {                                                                                        \
    if (!(condition)) ::groove::detail::argument_failed(__func__, what, #condition, __FILE__, __LINE__); \
  } while (false)
#endif
