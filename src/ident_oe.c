/* Output-error refinement of an identification by Levenberg-Marquardt
 * through the library's own simulator (see furuta/ident_oe.h). */
#include "furuta/ident_oe.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/lsq.h"
#include "furuta/replay.h"
#include "furuta/scenario.h"

void fu_oe_default_options(fu_oe_options *o)
{
    o->max_iter = 50;
    o->xtol = 1e-8;
}

/* Parameters that are friction levels or coefficients: kept >= 0. */
static int is_friction(int k)
{
    return k == FU_IDENT_TAU_C || k == FU_IDENT_TAU_V
           || k == FU_IDENT_TAU_C_THETA || k == FU_IDENT_B_THETA;
}

/* What every evaluation shares. */
typedef struct oe {
    const fu_ident_data *d;
    size_t nd;
    const fu_ident_options *o;
    const fu_ident_result *start;
    fu_replay_options ropt;
    double **theta;          /* per recording: theta + theta_offset */
    int *with_phi;           /* per recording: phi's residual counted */
    size_t m;                /* residuals (known after the first run) */
    double tp[FU_IDENT_MAX_FILES], rms_theta[FU_IDENT_MAX_FILES];
    int evaluations;
} oe;

/* The scenario of parameters p (all FU_IDENT_NPAR), the arm locked (gamma
 * 0, no arm friction: it stays at rest) when `locked`. Returns 0, or -1
 * with err set when p is no model the scenario loader accepts. */
static int make_scenario(const oe *e, const double *p, int locked,
                         fu_scenario *sc, fu_error *err)
{
    const double beta = p[FU_IDENT_BETA];
    const fu_ident_role *role = e->start->role;
    const double beta_s = role[FU_IDENT_BETA_S] == FU_IDENT_TIED
                          || role[FU_IDENT_BETA_S] == FU_IDENT_UNUSED
                          ? beta : p[FU_IDENT_BETA_S];
    char text[2048];
    int n = snprintf(text, sizeof text,
                     "[model]\nalpha = %.17g\nbeta = %.17g\nbeta_s = %.17g\n"
                     "gamma = %.17g\ndelta = %.17g\n",
                     locked ? beta : p[FU_IDENT_ALPHA], beta, beta_s,
                     locked ? 0.0 : p[FU_IDENT_GAMMA], p[FU_IDENT_DELTA]);
    if (locked)
        n += snprintf(text + n, sizeof text - (size_t)n,
                      "[friction]\nmodel = none\n");
    else
        n += snprintf(text + n, sizeof text - (size_t)n,
                      "[friction]\nmodel = coulomb\ntau_c = %.17g\n"
                      "tau_v = %.17g\n", p[FU_IDENT_TAU_C], p[FU_IDENT_TAU_V]);
    n += snprintf(text + n, sizeof text - (size_t)n,
                  "[pendulum_friction]\nmodel = coulomb\ntau_c = %.17g\n"
                  "tau_v = %.17g\n", p[FU_IDENT_TAU_C_THETA],
                  p[FU_IDENT_B_THETA]);
    if (e->o->R_m > 0.0)
        n += snprintf(text + n, sizeof text - (size_t)n,
                      "[motor]\nR_m = %.17g\nk_t = %.17g\nk_m = %.17g\n",
                      e->o->R_m, e->o->k_t, e->o->k_m);
    n += snprintf(text + n, sizeof text - (size_t)n,
                  "[input]\ntype = none\n[solver]\nt_end = 1\nrtol = 1e-12\n"
                  "atol = 1e-14\n");
    if (n <= 0 || (size_t)n >= sizeof text)
        return fu_error_set(err, "the model's scenario does not fit its "
                            "buffer");
    FILE *f = fmemopen(text, (size_t)n, "r");
    if (f == NULL)
        return fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
    const int rc = fu_scenario_load_stream(f, "<refined model>", NULL, 0, sc,
                                           err);
    fclose(f);
    return rc;
}

/* The residuals at p into res (NULL: only the sum of squares, into *ss).
 * Returns 0; -1 with err set when p is no model or a simulation failed
 * (err->code FU_ERR_NOMEM when out of memory). */
static int evaluate(oe *e, const double *p, double *res, double *ss,
                    fu_error *err)
{
    e->evaluations++;
    size_t m = 0;
    double sum = 0.0;
    int rc = 0;
    for (size_t f = 0; f < e->nd && rc == 0; f++) {
        const fu_ident_data *d = &e->d[f];
        fu_scenario sc;
        if (make_scenario(e, p, !e->with_phi[f], &sc, err) != 0)
            return -1;
        double *theta = e->theta[f];
        for (size_t k = 0; k < d->n; k++)
            theta[k] = d->theta[k] + p[FU_IDENT_THETA_OFFSET];
        fu_ident_data view = *d;
        view.theta = theta;
        if (!e->with_phi[f])
            view.phi = theta + d->n;    /* the arm locked: phi = 0 */
        fu_replay_result rr;
        rc = fu_replay_run(&sc, &view, &e->ropt, &rr, err);
        fu_scenario_free(&sc);
        if (rc != 0)
            break;
        double sth = 0.0;
        for (size_t k = 0; k < rr.n; k++) {
            const double *row = rr.sim + FU_REPLAY_COLS * k;
            const size_t j = rr.first + k;
            const double rt = row[1 + FU_Y_THETA] - theta[j];
            sth += rt * rt;
            if (res)
                res[m] = rt;
            m++;
            if (e->with_phi[f]) {
                const double rp = row[1 + FU_Y_PHI] - d->phi[j];
                sum += rp * rp;
                if (res)
                    res[m] = rp;
                m++;
            }
        }
        sum += sth;
        e->rms_theta[f] = fu_replay_rms(sth, rr.n);
        e->tp[f] = rr.tp_max;
        fu_replay_result_free(&rr);
    }
    if (rc != 0)
        return -1;
    if (e->m != 0 && m != e->m)
        return fu_error_set(err, "the number of compared samples changed "
                            "(%zu, then %zu)", e->m, m);
    e->m = m;
    *ss = sum;
    return isfinite(sum) ? 0 : fu_error_set(err, "the simulation's error "
                                            "is not finite");
}

/* err's message with `prefix` before it. */
static void rewrap(fu_error *err, const char *prefix)
{
    char msg[sizeof err->msg];
    snprintf(msg, sizeof msg, "%s", err->msg);
    const fu_error_code code = err->code;
    fu_error_clear(err);
    fu_error_code_set(err, code, "%s%s", prefix, msg);
}

/* The scale of parameter k for the difference steps. */
static double scale_of(const oe *e, const double *p, int k)
{
    if (p[k] != 0.0)
        return fabs(p[k]);
    if (e->start->se[k] > 0.0)
        return e->start->se[k];
    return k == FU_IDENT_THETA_OFFSET ? 1e-3 : 1e-6;
}

fu_ident_status fu_oe_refine(const fu_ident_data *d, size_t nd,
                             const fu_ident_options *o,
                             const fu_ident_result *start,
                             const fu_oe_options *ro, fu_oe_result *r,
                             fu_error *err)
{
    memset(r, 0, sizeof *r);
    memcpy(r->p, start->p, sizeof r->p);
    double p[FU_IDENT_NPAR], ss = 0.0;
    memcpy(p, start->p, sizeof p);
    r->nfiles = nd;
    const int nf = start->nfree;
    r->nfree = nf;
    memcpy(r->free_index, start->free_index, sizeof r->free_index);
    if (nf == 0) {
        fu_error_set(err, "--refine: nothing to refine (every parameter "
                     "is fixed)");
        return FU_IDENT_BAD_OPTIONS;
    }
    oe e = { .d = d, .nd = nd, .o = o, .start = start };
    fu_replay_default_options(&e.ropt);
    e.ropt.cutoff = o->cutoff;
    e.ropt.delay = start->delay;
    e.ropt.trim_start = o->trim_start;
    e.ropt.trim_end = o->trim_end;
    fu_ident_status st = FU_IDENT_NOMEM;
    double *res = NULL, *jac = NULL, *trial_res = NULL, *a = NULL, *y = NULL;
    e.theta = calloc(nd, sizeof *e.theta);
    e.with_phi = calloc(nd, sizeof *e.with_phi);
    if (e.theta == NULL || e.with_phi == NULL)
        goto nomem;
    for (size_t f = 0; f < nd; f++) {
        if (o->pendulum_only && !d[f].no_phi) {
            fu_error_set(err, "--refine: %s has a phi column, but with "
                         "--pendulum-only there is no arm model to simulate "
                         "it with (the refinement simulates the arm locked: "
                         "give the recording without phi)",
                         d[f].name ? d[f].name : "a recording");
            st = FU_IDENT_BAD_OPTIONS;
            goto done;
        }
        /* a recording without phi: the arm was locked */
        e.with_phi[f] = !d[f].no_phi && !o->pendulum_only;
        /* theta + offset, then n zeros for a locked arm's phi */
        e.theta[f] = calloc(2 * d[f].n, sizeof *e.theta[f]);
        if (e.theta[f] == NULL)
            goto nomem;
    }
    if (evaluate(&e, p, NULL, &ss, err) != 0) {
        if (err->code == FU_ERR_NOMEM)
            goto nomem;
        rewrap(err, "--refine: the equation-error estimate cannot be "
               "simulated: ");
        st = FU_IDENT_NOT_IDENTIFIED;
        goto done;
    }
    const size_t m = e.m;
    r->m = m;
    r->rms_before = sqrt(ss / (double)m);
    for (size_t f = 0; f < nd; f++) {
        r->theta_before[f] = e.rms_theta[f];
        r->tp_before[f] = e.tp[f];
    }
    if (m <= (size_t)nf) {
        fu_error_set(err, "--refine: %zu compared samples for %d parameters",
                     m, nf);
        st = FU_IDENT_NOT_IDENTIFIED;
        goto done;
    }
    res = malloc(m * sizeof *res);
    trial_res = malloc(m * sizeof *trial_res);
    jac = malloc(m * (size_t)nf * sizeof *jac);
    a = malloc((m + (size_t)nf) * (size_t)nf * sizeof *a);
    y = malloc((m + (size_t)nf) * sizeof *y);
    if (!res || !trial_res || !jac || !a || !y)
        goto nomem;
    if (evaluate(&e, p, res, &ss, err) != 0)
        goto failed;
    double lambda = 1e-3;
    double colnorm[FU_IDENT_NPAR], gn[FU_IDENT_NPAR];
    st = FU_IDENT_NOT_IDENTIFIED;
    for (;;) {
        if (r->iterations == ro->max_iter) {
            fu_error_set(err, "--refine: no convergence in %d iterations "
                         "(RMS %.6g rad from %.6g rad)", ro->max_iter,
                         sqrt(ss / (double)m), r->rms_before);
            goto done;
        }
        r->iterations++;
        /* the Jacobian, column by column */
        for (int j = 0; j < nf; j++) {
            const int k = start->free_index[j];
            const double h = FU_OE_FD_STEP * scale_of(&e, p, k);
            const int forward = is_friction(k) && p[k] - h < 0.0;
            double q[FU_IDENT_NPAR], ssq;
            memcpy(q, p, sizeof q);
            q[k] = p[k] + h;
            double *col = jac + (size_t)j * m;
            if (evaluate(&e, q, col, &ssq, err) != 0)
                goto failed;
            if (forward) {
                for (size_t i = 0; i < m; i++)
                    col[i] = (col[i] - res[i]) / h;
            } else {
                q[k] = p[k] - h;
                if (evaluate(&e, q, trial_res, &ssq, err) != 0)
                    goto failed;
                for (size_t i = 0; i < m; i++)
                    col[i] = (col[i] - trial_res[i]) / (2 * h);
            }
            double s2 = 0.0;
            for (size_t i = 0; i < m; i++)
                s2 += col[i] * col[i];
            colnorm[j] = sqrt(s2);
            if (!(colnorm[j] > 0.0)) {
                fu_error_set(err, "--refine: the simulation does not depend "
                             "on %s", fu_ident_param_name(k));
                goto done;
            }
        }
        /* standard errors at p (from the undamped factor) */
        {
            double rr[FU_LSQ_MAX * FU_LSQ_MAX], diag[FU_LSQ_MAX];
            for (int j = 0; j < nf; j++)
                for (size_t i = 0; i < m; i++)
                    a[(size_t)j * m + i] = jac[(size_t)j * m + i] / colnorm[j];
            memcpy(y, res, m * sizeof *y);
            fu_lsq_qr((int)m, nf, a, y, rr);
            double sv[FU_LSQ_MAX], v[FU_LSQ_MAX * FU_LSQ_MAX];
            if (fu_lsq_inverse_diag(nf, rr, diag) != 0
                || fu_lsq_svd(nf, rr, sv, v) != 0
                || !(sv[nf - 1] > FU_IDENT_RANK_TOL * sv[0])) {
                fu_error_set(err, "--refine: the recordings do not determine "
                             "the free parameters (singular Jacobian)");
                goto done;
            }
            r->cond = sv[0] / sv[nf - 1];
            /* the undamped (Gauss-Newton) step, for the stall test */
            double x[FU_LSQ_MAX];
            if (fu_lsq_solve_r(nf, rr, y, x) != 0) {
                fu_error_set(err, "--refine: the recordings do not "
                             "determine the free parameters (singular "
                             "Jacobian)");
                goto done;
            }
            for (int j = 0; j < nf; j++)
                gn[j] = -x[j] / colnorm[j];
            const double s2 = ss / (double)(m - (size_t)nf);
            for (int j = 0; j < nf; j++) {
                const int k = start->free_index[j];
                r->se[k] = sqrt(s2 * diag[j]) / colnorm[j];
            }
        }
        /* the gradient's direction, for the bounds */
        int active[FU_IDENT_NPAR] = { 0 };
        for (int j = 0; j < nf; j++) {
            const int k = start->free_index[j];
            double g = 0.0;
            for (size_t i = 0; i < m; i++)
                g += jac[(size_t)j * m + i] * res[i];
            active[j] = is_friction(k) && p[k] == 0.0 && g > 0.0;
        }
        int accepted = 0, small = 0;
        double dp[FU_IDENT_NPAR] = { 0 };
        for (int tries = 0; tries < 30 && !accepted; tries++) {
            /* [J D^-1; sqrt(lambda) I] x = [-r; 0] on the inactive columns */
            int cols[FU_IDENT_NPAR], nc = 0;
            for (int j = 0; j < nf; j++)
                if (!active[j])
                    cols[nc++] = j;
            if (nc == 0) {
                small = 1;
                break;
            }
            const size_t mm = m + (size_t)nc;
            for (int c = 0; c < nc; c++) {
                double *col = a + (size_t)c * mm;
                const double *jc = jac + (size_t)cols[c] * m;
                for (size_t i = 0; i < m; i++)
                    col[i] = jc[i] / colnorm[cols[c]];
                for (int i = 0; i < nc; i++)
                    col[m + (size_t)i] = i == c ? sqrt(lambda) : 0.0;
            }
            for (size_t i = 0; i < m; i++)
                y[i] = -res[i];
            for (int i = 0; i < nc; i++)
                y[m + (size_t)i] = 0.0;
            double rr[FU_LSQ_MAX * FU_LSQ_MAX], x[FU_LSQ_MAX];
            fu_lsq_qr((int)mm, nc, a, y, rr);
            if (fu_lsq_solve_r(nc, rr, y, x) != 0) {
                lambda *= 10;
                continue;
            }
            double q[FU_IDENT_NPAR];
            memcpy(q, p, sizeof q);
            small = 1;
            for (int j = 0; j < nf; j++)
                dp[j] = 0.0;
            for (int c = 0; c < nc; c++) {
                const int j = cols[c], k = start->free_index[j];
                dp[j] = x[c] / colnorm[j];
                q[k] = p[k] + dp[j];
                if (is_friction(k) && q[k] < 0.0) {
                    q[k] = 0.0;
                    dp[j] = -p[k];
                }
                if (fabs(dp[j]) > ro->xtol * fmax(fabs(p[k]), r->se[k]))
                    small = 0;
            }
            double ss_trial;
            fu_error e2;
            fu_error_clear(&e2);
            const int bad = evaluate(&e, q, trial_res, &ss_trial, &e2);
            if (bad == 0 && ss_trial <= ss) {
                accepted = 1;
                memcpy(p, q, sizeof p);
                memcpy(res, trial_res, m * sizeof *res);
                ss = ss_trial;
                lambda = fmax(lambda / 10, 1e-12);
            } else {
                if (e2.code == FU_ERR_NOMEM)
                    goto nomem;
                if (small)
                    break;    /* tiny steps no longer decrease the sum */
                lambda *= 10;
            }
        }
        if (accepted && small) {
            r->converged = 1;
            break;
        }
        if (!accepted) {
            /* no decrease: at the minimum within the simulation's error
             * when the undamped step is negligible against the
             * uncertainty */
            double worst = 0.0;
            int tiny = 1;
            for (int j = 0; j < nf; j++) {
                const int k = start->free_index[j];
                if (active[j])
                    continue;
                worst = fmax(worst, fabs(gn[j]) / r->se[k]);
                if (fabs(gn[j]) > ro->xtol * fmax(fabs(p[k]), r->se[k]))
                    tiny = 0;
            }
            if (worst <= FU_OE_STALL || tiny
                || sqrt(ss / (double)m) <= FU_OE_FLOOR) {
                r->converged = 2;
                break;
            }
            fu_error_set(err, "--refine: no step decreases the error any "
                         "more, yet the last one (%.3g standard errors) is "
                         "not negligible", worst);
            goto done;
        }
    }
    /* the final figures at p */
    if (evaluate(&e, p, res, &ss, err) != 0)
        goto failed;
    memcpy(r->p, p, sizeof r->p);
    r->rms_after = sqrt(ss / (double)m);
    for (size_t f = 0; f < nd; f++) {
        r->theta_after[f] = e.rms_theta[f];
        r->tp_after[f] = e.tp[f];
    }
    st = FU_IDENT_OK;
    goto done;
failed:
    if (err->code == FU_ERR_NOMEM)
        goto nomem;
    rewrap(err, "--refine: a simulation failed: ");
    st = FU_IDENT_NOT_IDENTIFIED;
    goto done;
nomem:
    fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
    st = FU_IDENT_NOMEM;
done:
    memcpy(r->p, p, sizeof r->p);
    r->evaluations = e.evaluations;
    free(y);
    free(a);
    free(jac);
    free(trial_res);
    free(res);
    if (e.theta)
        for (size_t f = 0; f < nd; f++)
            free(e.theta[f]);
    free(e.theta);
    free(e.with_phi);
    return st;
}
