/* Micro-benchmark (not a test): nanoseconds per number for fu_fmt_g and
 * for snprintf("%.*g"), on (i) random doubles of simulation-like
 * magnitudes, |x| log-uniform in 1e-12..1e3 with random signs, and (ii)
 * random bit patterns (finite). Usage: bench_fmt [PRECISION [COUNT]]
 * (default 17 and 1000000). */
#include "rng.h"
#include "furuta/fmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;

static uint64_t next_random(void)
{
    return rng_splitmix64(&rng_state);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static size_t sink;

static double time_fu(const double *v, size_t n, int prec)
{
    char buf[FU_FMT_BUF];
    const double t0 = now();
    for (size_t i = 0; i < n; i++)
        sink += (size_t)fu_fmt_g(buf, v[i], prec);
    return (now() - t0) / (double)n * 1e9;
}

static double time_snprintf(const double *v, size_t n, int prec)
{
    char buf[FU_FMT_BUF];
    const double t0 = now();
    for (size_t i = 0; i < n; i++)
        sink += (size_t)snprintf(buf, sizeof buf, "%.*g", prec, v[i]);
    return (now() - t0) / (double)n * 1e9;
}

static void report(const char *what, const double *v, size_t n, int prec)
{
    char buf[FU_FMT_BUF];
    fu_fmt_g(buf, 1.0, prec);               /* the table, built once */
    double best_fu = 1e30, best_sn = 1e30;
    for (int rep = 0; rep < 3; rep++) {
        const double fu = time_fu(v, n, prec), sn = time_snprintf(v, n, prec);
        best_fu = fu < best_fu ? fu : best_fu;
        best_sn = sn < best_sn ? sn : best_sn;
    }
    printf("%-28s %%.%dg  fu_fmt_g %7.1f ns   snprintf %7.1f ns   %5.1fx\n",
           what, prec, best_fu, best_sn, best_sn / best_fu);
}

int main(int argc, char **argv)
{
    const int prec = argc > 1 ? atoi(argv[1]) : 17;
    const size_t n = argc > 2 ? (size_t)atol(argv[2]) : 1000000;
    double *v = malloc(n * sizeof *v);
    if (!v || prec < 1 || prec > 17 || n == 0) {
        fprintf(stderr, "usage: bench_fmt [PRECISION 1..17 [COUNT]]\n");
        return 2;
    }
    for (size_t i = 0; i < n; i++) {
        const double u = (double)(next_random() >> 11) * 0x1p-53;
        v[i] = (next_random() & 1 ? -1 : 1) * pow(10, -12 + 15 * u);
    }
    report("simulation-like 1e-12..1e3", v, n, prec);
    for (size_t i = 0; i < n; i++) {
        uint64_t bits;
        do
            bits = next_random();
        while ((bits >> 52 & 0x7ff) == 0x7ff);
        memcpy(&v[i], &bits, sizeof bits);
    }
    report("random bit patterns", v, n, prec);
    free(v);
    return sink == 0;
}
