/* CHECK and CHECK_NEAR for the C API test programs (tests/capi): a failed check prints the file,
 * line and expression and counts itself in g_failures, one counter per file (static), which the
 * file's test function or main returns. */
#ifndef ACLIGHT_TESTS_CAPI_CHECK_H
#define ACLIGHT_TESTS_CAPI_CHECK_H

#include <math.h>
#include <stdio.h>

static int g_failures = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++g_failures;                                                            \
    }                                                                          \
  } while (0)

#define CHECK_NEAR(a, b, tol)                                                                   \
  do {                                                                                          \
    double a_ = (a), b_ = (b);                                                                  \
    if (!(fabs(a_ - b_) <= (tol))) {                                                            \
      fprintf(stderr, "%s:%d: %s = %.9g, expected %.9g (tol %g)\n", __FILE__, __LINE__, #a, a_, \
              b_, (double)(tol));                                                               \
      ++g_failures;                                                                             \
    }                                                                                           \
  } while (0)

#endif /* ACLIGHT_TESTS_CAPI_CHECK_H */
