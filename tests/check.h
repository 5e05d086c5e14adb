/* A minimal check harness shared by the C test programs: each failed check
 * prints where and why and the program exits 1 at the end (check_done). */
#ifndef FURUTA_TESTS_CHECK_H
#define FURUTA_TESTS_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_failures;

#define CHECK(cond) do { \
    if (!(cond)) { \
        fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
        check_failures++; \
    } } while (0)

/* |got - want| <= abs_tol + rel_tol * |want| */
#define CHECK_CLOSE(got, want, rel_tol, abs_tol) do { \
    double check_g_ = (got), check_w_ = (want); \
    double check_e_ = fabs(check_g_ - check_w_); \
    if (!(check_e_ <= (abs_tol) + (rel_tol) * fabs(check_w_))) { \
        fprintf(stderr, "%s:%d: %s = %.17g, want %.17g (error %.3g)\n", \
                __FILE__, __LINE__, #got, check_g_, check_w_, check_e_); \
        check_failures++; \
    } } while (0)

static inline int check_done(void)
{
    if (check_failures)
        fprintf(stderr, "%d check(s) failed\n", check_failures);
    return check_failures ? 1 : 0;
}

#endif
