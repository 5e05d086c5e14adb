/* The output-error refinement (furuta/ident_oe.h) through the library: a
 * recording made by the library's own simulator with known parameters
 * (both joints at rest for 0.5 s, so that replay's measured initial state
 * is exact, then a held +-6 mN m pseudo-random torque), refined from
 * starts 10 % off every parameter, must come back to the truth to 1e-6;
 * and the refusals: nothing free, too few iterations. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "furuta/ident.h"
#include "furuta/ident_oe.h"
#include "furuta/scenario.h"
#include "furuta/sim.h"

enum { N = 1501 };
static const double DT = 0.004;

static const char *const model =
    "[model]\nalpha = 3.3e-4\nbeta = 1.3e-4\ngamma = 1.2e-4\ndelta = 0.015\n"
    "[friction]\nmodel = coulomb\ntau_c = 2e-3\ntau_v = 5e-4\n"
    "[pendulum_friction]\nmodel = coulomb\ntau_c = 5e-6\ntau_v = 5e-6\n"
    "[initial]\ntheta = 3.141592653589793\n"
    "[input]\ntype = none\n[solver]\nt_end = 6\n";

/* The truth, in fu_ident order (beta_s tied, theta_offset 0). */
static const double truth[FU_IDENT_NPAR] = {
    3.3e-4, 1.3e-4, 1.3e-4, 1.2e-4, 0.015, 2e-3, 5e-4, 5e-6, 5e-6, 0.0
};

typedef struct rec {
    size_t n;
    double t[N], phi[N], theta[N], tau[N];
} rec;

static int collect(void *ctx, const fu_sample *s)
{
    rec *r = ctx;
    if (r->n == N)
        return 0;
    r->t[r->n] = s->t;
    r->phi[r->n] = s->y[0];
    r->theta[r->n] = s->y[2];
    r->n++;
    return 0;
}

static int make_recording(rec *r)
{
    static double tt[N], uu[N];
    unsigned state = 0x2b;
    for (int k = 0; k < N; k++) {
        tt[k] = k * DT;
        if (k * DT >= 0.5 && k % 20 == 0) {   /* a 7-bit LFSR */
            const unsigned bit = ((state >> 6) ^ (state >> 5)) & 1;
            state = ((state << 1) | bit) & 0x7f;
        }
        uu[k] = k * DT < 0.5 ? 0.0 : (state & 1 ? 0.006 : -0.006);
        r->tau[k] = uu[k];
    }
    FILE *f = fmemopen((void *)model, strlen(model), "r");
    fu_scenario sc;
    fu_error err;
    fu_error_clear(&err);
    if (f == NULL || fu_scenario_load_stream(f, "model", NULL, 0, &sc, &err)) {
        fprintf(stderr, "loading the model: %s\n", err.msg);
        if (f)
            fclose(f);
        return -1;
    }
    fclose(f);
    fu_scenario s = sc;
    memset(&s.in, 0, sizeof s.in);
    s.in.type = FU_INPUT_TABLE;
    s.in.n = N;
    s.in.t = tt;
    s.in.u = uu;
    s.in.interpolation = FU_INTERP_HOLD;
    s.dt = DT;
    s.events = 0;
    r->n = 0;
    const fu_sim_sink sink = { collect, NULL, r, NULL };
    const int ok = fu_sim_run(&s, &sink, NULL, &err) == FU_SIM_OK;
    fu_scenario_free(&sc);
    if (!ok || r->n != N) {
        fprintf(stderr, "simulating: %s (%zu rows)\n", err.msg, r->n);
        return -1;
    }
    return 0;
}

int main(void)
{
    static rec r;
    if (make_recording(&r) != 0)
        return 1;
    fu_ident_data d;
    memset(&d, 0, sizeof d);
    d.n = N;
    d.t = r.t;
    d.phi = r.phi;
    d.theta = r.theta;
    d.tau = r.tau;
    d.input = FU_IDENT_IN_TAU;
    d.name = "sim";

    fu_ident_options o;
    fu_ident_default_options(&o);
    o.role[FU_IDENT_TAU_C_THETA] = FU_IDENT_FREE;
    o.role[FU_IDENT_B_THETA] = FU_IDENT_FREE;
    static fu_ident_result ls, start;
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_ident_run(&d, &o, &ls, &err) == FU_IDENT_OK);
    CHECK(ls.nfree == 8);

    fu_oe_options ro;
    fu_oe_default_options(&ro);
    static fu_oe_result oe;
    /* starts 10 % off, in both directions */
    for (int sign = -1; sign <= 1; sign += 2) {
        start = ls;
        for (int j = 0; j < start.nfree; j++) {
            const int k = start.free_index[j];
            start.p[k] = truth[k] * (1.0 + 0.1 * sign * (j % 2 ? -1 : 1));
        }
        fu_error_clear(&err);
        const fu_ident_status st = fu_oe_refine(&d, 1, &o, &start, &ro, &oe,
                                                &err);
        if (st != FU_IDENT_OK)
            fprintf(stderr, "refine: %s\n", err.msg);
        CHECK(st == FU_IDENT_OK);
        CHECK(oe.converged > 0);
        CHECK(oe.rms_before > 1e-3);
        CHECK(oe.rms_after <= FU_OE_FLOOR);
        CHECK(oe.m == 2 * (size_t)(N - 23));   /* replay's first sample */
        for (int j = 0; j < oe.nfree; j++) {
            const int k = oe.free_index[j];
            CHECK_CLOSE(oe.p[k], truth[k], 1e-6, 0.0);
            CHECK(oe.se[k] > 0.0);
        }
        printf("from %+d0 %%: %d iterations, %d simulations, RMS %.3g -> "
               "%.3g rad\n", sign, oe.iterations, oe.evaluations,
               oe.rms_before, oe.rms_after);
    }

    /* too few iterations: not converged, the last values kept */
    ro.max_iter = 1;
    fu_error_clear(&err);
    CHECK(fu_oe_refine(&d, 1, &o, &start, &ro, &oe, &err)
          == FU_IDENT_NOT_IDENTIFIED);
    CHECK(strstr(err.msg, "no convergence in 1 iterations") != NULL);
    CHECK(oe.iterations == 1);

    /* nothing free */
    fu_oe_default_options(&ro);
    start = ls;
    start.nfree = 0;
    fu_error_clear(&err);
    CHECK(fu_oe_refine(&d, 1, &o, &start, &ro, &oe, &err)
          == FU_IDENT_BAD_OPTIONS);
    CHECK(strstr(err.msg, "nothing to refine") != NULL);
    return check_done();
}
