/* The scenario loader out of memory: every allocation of the loader's own
 * (malloc wrapped with -Wl,--wrap=malloc) is made to fail in turn, the
 * k-th for k = 1, 2, ... until a load makes fewer than k. Each failed load
 * must be "FILE:LINE: out of memory" (or "out of memory") with the code
 * FU_ERR_NOMEM, exit status 1 as furuta-sim(1) documents, never a
 * scenario error (status 2): a file key's copy once reported its failure
 * as a bad value. Runs in tests/scenario for table.ini and torque.csv. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "furuta/scenario.h"

void *__real_malloc(size_t n);
void *__wrap_malloc(size_t n);

static long fail_at;    /* the fail_at-th malloc fails; 0: none */
static long count;

void *__wrap_malloc(size_t n)
{
    if (fail_at > 0 && ++count == fail_at)
        return NULL;
    return __real_malloc(n);
}

static int ends_with(const char *s, const char *tail)
{
    const size_t n = strlen(s), k = strlen(tail);
    return n >= k && strcmp(s + n - k, tail) == 0;
}

int main(void)
{
    static const char *const sets[] = { "input.file=torque.csv" };
    long failed = 0;
    for (fail_at = 1;; fail_at++) {
        count = 0;
        fu_scenario sc;
        fu_error err;
        fu_error_clear(&err);
        const int rc = fu_scenario_load("table.ini", sets, 1, &sc, &err);
        const long made = count;
        if (rc == 0) {
            fu_scenario_free(&sc);
            if (made < fail_at)
                break;      /* no allocation was left to fail */
            fprintf(stderr, "allocation %ld failed, the load succeeded\n",
                    fail_at);
            check_failures++;
            continue;
        }
        failed++;
        if (err.code != FU_ERR_NOMEM
            || fu_error_exit_status(&err) != FU_EXIT_INTERNAL
            || !ends_with(err.msg, "out of memory")) {
            fprintf(stderr, "allocation %ld failed: code %d, status %d, "
                    "'%s'\n", fail_at, (int)err.code,
                    fu_error_exit_status(&err), err.msg);
            check_failures++;
        }
        if (fail_at > 10000) {
            fprintf(stderr, "more than 10000 allocations\n");
            return 1;
        }
    }
    CHECK(failed > 0);
    printf("%ld allocations made to fail\n", failed);
    return check_done();
}
