/* test.h - the whole test framework: CHECK inside a test function that
 * returns 0, RUN it from main, TEST_END() prints "N passed, N failed". */
#ifndef CADOLP_TEST_H
#define CADOLP_TEST_H

#include <math.h>
#include <stdio.h>

static int t_pass, t_fail;
#define CHECK(c) do { if (!(c)) { fprintf(stderr, \
    "%s:%d: check failed: %s\n", __FILE__, __LINE__, #c); return 1; } } while (0)
#define CHECK_NEAR(a, b, tol) do { double a_ = (a), b_ = (b); if (!(fabs(a_ - b_) <= (tol))) { \
    fprintf(stderr, "%s:%d: check failed: %s = %.9g, %s = %.9g (tol %g)\n", __FILE__, __LINE__, \
    #a, a_, #b, b_, (double)(tol)); return 1; } } while (0)
#define RUN(fn) do { if (fn() == 0) t_pass++; else { t_fail++; \
    fprintf(stderr, "FAILED: %s\n", #fn); } } while (0)
#define TEST_END() (printf("%d passed, %d failed\n", t_pass, t_fail), t_fail != 0)

#endif
