/* The output module (furuta/output.h): a library caller running a
 * scenario through fu_output gets the bytes furuta-sim writes for it, with
 * the [output] measurement model applied: the CSV trajectory on standard
 * output, the .npy trajectory and the events file. And the measurement
 * model does change the rows here (the comparison is not of exact rows).
 *
 *     unit_output FURUTA_SIM SCENARIO      (a scenario with noise_std,
 *                                           encoder_counts and events) */
#include "check.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "furuta/output.h"
#include "furuta/scenario.h"
#include "furuta/sim.h"

typedef struct bytes {
    char *data;
    size_t n;
} bytes;

/* All of fp from its beginning. */
static bytes slurp(FILE *fp)
{
    bytes b = { NULL, 0 };
    size_t cap = 0;
    char buf[1 << 14];
    size_t k;
    rewind(fp);
    while ((k = fread(buf, 1, sizeof buf, fp)) > 0) {
        if (b.n + k > cap) {
            cap = 2 * (b.n + k);
            b.data = realloc(b.data, cap);
            if (b.data == NULL) {
                fprintf(stderr, "out of memory\n");
                exit(1);
            }
        }
        memcpy(b.data + b.n, buf, k);
        b.n += k;
    }
    return b;
}

static int same(const bytes *a, const bytes *b)
{
    return a->n == b->n && (a->n == 0 || memcmp(a->data, b->data, a->n) == 0);
}

/* Runs sc through the library's outputs into traj (and events). */
static void run_library(const fu_scenario *sc, FILE *traj,
                        fu_output_format format, FILE *events)
{
    fu_error err;
    fu_error_clear(&err);
    fu_output out;
    CHECK(fu_output_open(&out, sc, traj, "trajectory", format, events,
                         "events", &err) == 0);
    const fu_sim_sink sink = fu_output_sink(&out, NULL);
    CHECK(fu_sim_run(sc, &sink, NULL, &err) == FU_SIM_OK);
    CHECK(fu_output_finish(&out, &err) == 0);
    CHECK(out.rows > 100);
    if (err.set)
        fprintf(stderr, "%s\n", err.msg);
    CHECK(fflush(traj) == 0);
    CHECK(events == NULL || fflush(events) == 0);
}

/* furuta-sim ARGS: its standard output, and its exit status 0. */
static bytes run_cli(const char *cmd)
{
    FILE *p = popen(cmd, "r");
    CHECK(p != NULL);
    if (p == NULL)
        exit(1);
    bytes b = { NULL, 0 };
    size_t cap = 0, k;
    char buf[1 << 14];
    while ((k = fread(buf, 1, sizeof buf, p)) > 0) {
        if (b.n + k > cap) {
            cap = 2 * (b.n + k);
            b.data = realloc(b.data, cap);
            if (b.data == NULL)
                exit(1);
        }
        memcpy(b.data + b.n, buf, k);
        b.n += k;
    }
    CHECK(pclose(p) == 0);
    return b;
}

static bytes file_bytes(const char *path)
{
    FILE *fp = fopen(path, "rb");
    CHECK(fp != NULL);
    if (fp == NULL)
        exit(1);
    bytes b = slurp(fp);
    fclose(fp);
    return b;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: unit_output FURUTA_SIM SCENARIO\n");
        return 2;
    }
    const char *exe = argv[1], *path = argv[2];
    fu_scenario sc;
    fu_error err;
    fu_error_clear(&err);
    if (fu_scenario_load(path, NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    CHECK(fu_measure_active(&sc.meas));

    /* CSV to a memory stream, events to another */
    char *csv = NULL, *ev = NULL;
    size_t ncsv = 0, nev = 0;
    FILE *m = open_memstream(&csv, &ncsv), *e = open_memstream(&ev, &nev);
    CHECK(m != NULL && e != NULL);
    run_library(&sc, m, FU_OUTPUT_CSV, e);
    const bytes lib_csv = { csv, ncsv }, lib_ev = { ev, nev };

    char evpath[] = "/tmp/unit_output_events.XXXXXX";
    const int evfd = mkstemp(evpath);
    CHECK(evfd >= 0);
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "'%s' --events '%s' '%s'", exe, evpath, path);
    const bytes cli_csv = run_cli(cmd);
    const bytes cli_ev = file_bytes(evpath);
    CHECK(same(&lib_csv, &cli_csv));
    CHECK(same(&lib_ev, &cli_ev));
    CHECK(lib_ev.n > strlen("t,from_mode,to_mode,cause\n"));

    /* .npy to a seekable stream (the header is rewritten at the end) */
    char npypath[] = "/tmp/unit_output_npy.XXXXXX";
    const int npyfd = mkstemp(npypath);
    CHECK(npyfd >= 0);
    FILE *t = tmpfile();
    CHECK(t != NULL);
    run_library(&sc, t, FU_OUTPUT_NPY, NULL);
    const bytes lib_npy = slurp(t);
    snprintf(cmd, sizeof cmd, "'%s' --format npy -o '%s' '%s'", exe,
             npypath, path);
    bytes none = run_cli(cmd);
    CHECK(none.n == 0);
    const bytes cli_npy = file_bytes(npypath);
    CHECK(same(&lib_npy, &cli_npy));

    /* without the measurement model the rows differ: what was compared
     * above are measured rows */
    fu_scenario exact = sc;
    exact.meas.encoder_counts = 0;
    exact.meas.noise_std = 0;
    char *x = NULL;
    size_t nx = 0;
    FILE *xm = open_memstream(&x, &nx);
    CHECK(xm != NULL);
    run_library(&exact, xm, FU_OUTPUT_CSV, NULL);
    const bytes lib_exact = { x, nx };
    CHECK(lib_exact.n > 0 && !same(&lib_exact, &lib_csv));

    fclose(m);
    fclose(e);
    fclose(t);
    fclose(xm);
    free(csv);
    free(ev);
    free(x);
    free(cli_csv.data);
    free(cli_ev.data);
    free(lib_npy.data);
    free(cli_npy.data);
    free(none.data);
    close(evfd);
    close(npyfd);
    unlink(evpath);
    unlink(npypath);
    fu_scenario_free(&sc);
    return check_done();
}
