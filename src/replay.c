/* Replay: simulate a recording's input through a scenario from the measured
 * state and measure the prediction errors (see furuta/replay.h). */
#include "furuta/replay.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/control.h"
#include "furuta/sim.h"

void fu_replay_default_options(fu_replay_options *o)
{
    fu_ident_options io;
    fu_ident_default_options(&io);
    memset(o, 0, sizeof *o);
    o->cutoff = io.cutoff;
}

void fu_replay_err_add(fu_replay_err *a, const fu_replay_err *b)
{
    a->n += b->n;
    a->ss_phi += b->ss_phi;
    a->ss_theta += b->ss_theta;
    a->max_phi = fmax(a->max_phi, b->max_phi);
    a->max_theta = fmax(a->max_theta, b->max_theta);
}

double fu_replay_rms(double ss, size_t n)
{
    return n > 0 ? sqrt(ss / (double)n) : NAN;
}

static void err_count(fu_replay_err *e, double dphi, double dtheta)
{
    e->n++;
    e->ss_phi += dphi * dphi;
    e->ss_theta += dtheta * dtheta;
    e->max_phi = fmax(e->max_phi, fabs(dphi));
    e->max_theta = fmax(e->max_theta, fabs(dtheta));
}

/* The simulator's rows of one run: t, phi, phidot, theta, thetadot each. */
enum { ROW = 5 };
typedef struct rows {
    size_t n, cap;
    double *v;
    int nomem;
} rows;

static int collect(void *ctx, const fu_sample *s)
{
    rows *r = ctx;
    if (r->n == r->cap) {
        const size_t cap = r->cap ? 2 * r->cap : 256;
        double *v = realloc(r->v, cap * ROW * sizeof *v);
        if (v == NULL) {
            r->nomem = 1;
            return -1;
        }
        r->v = v;
        r->cap = cap;
    }
    double *row = r->v + ROW * r->n++;
    row[0] = s->t;
    memcpy(row + 1, s->y, FU_NSTATE * sizeof *row);
    return 0;
}

/* The state at time tau inside the rows' span: angles by cubic Hermite
 * interpolation on the rows' angles and rates (error O(dt^4) on smooth
 * stretches), rates linearly. *at is a cursor for increasing tau. */
static void interpolate(const rows *r, double tau, size_t *at, double x[4])
{
    size_t k = *at;
    while (k + 2 < r->n && r->v[ROW * (k + 1)] <= tau)
        k++;
    *at = k;
    const double *a = r->v + ROW * k;
    if (k + 1 >= r->n) {
        memcpy(x, a + 1, FU_NSTATE * sizeof *x);
        return;
    }
    const double *b = a + ROW;
    const double h = b[0] - a[0];
    const double s = fmin(fmax((tau - a[0]) / h, 0.0), 1.0);
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
    const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    for (int j = FU_Y_PHI; j <= FU_Y_THETA; j += 2) {   /* angle, its rate */
        const double p0 = a[1 + j], m0 = a[2 + j];
        const double p1 = b[1 + j], m1 = b[2 + j];
        x[j] = h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1;
        x[j + 1] = m0 + s * (m1 - m0);
    }
}

/* What every run of one recording shares. */
typedef struct replay {
    const fu_scenario *sc;
    const fu_ident_data *d;
    double *t, *u;            /* the input table of a run (scratch) */
    double *est[FU_NSTATE];   /* smoothed phi, phidot, theta, thetadot */
    unsigned char *ok;        /* est[] valid at the sample */
    double dt;                /* the rows' spacing */
    double delay;             /* of the input [s] */
    rows out;
    fu_error *err;
} replay;

/* One run from sample i (measured state) to time t_stop of the recording:
 * rows into rp->out. */
static int simulate(replay *rp, size_t i, double t_stop)
{
    const fu_ident_data *d = rp->d;
    const double t0 = d->t[i];
    fu_scenario s = *rp->sc;
    /* The input: the recording's samples as a zero-order hold, on the
     * run's clock (t = 0 at sample i), each stamp moved later by the
     * delay. Every sample up to the end of the run is in
     * the table, those before the start included: a delayed input reaches
     * back before it. */
    const double delay = rp->delay;
    size_t hi = i;
    while (hi + 1 < d->n && d->t[hi + 1] + delay - t0 < t_stop - t0)
        hi++;
    for (size_t k = 0; k <= hi; k++) {
        rp->t[k] = d->t[k] - t0 + delay;
        rp->u[k] = d->tau ? d->tau[k] : 0.0;
    }
    memset(&s.in, 0, sizeof s.in);
    s.in.type = FU_INPUT_TABLE;
    s.in.n = hi + 1;
    s.in.t = rp->t;
    s.in.u = rp->u;
    s.in.interpolation = FU_INTERP_HOLD;
    s.in.delay = 0.0;
    s.ctl.law = FU_LAW_OPEN;
    for (int j = 0; j < FU_NSTATE; j++)
        s.y0[j] = rp->est[j][i];
    s.t_end = t_stop - t0;
    s.dt = fmin(rp->dt, s.t_end);
    s.events = 0;
    rp->out.n = 0;
    const fu_sim_sink sink = { collect, NULL, &rp->out, NULL };
    fu_error e;
    fu_error_clear(&e);
    if (fu_sim_run(&s, &sink, NULL, &e) == FU_SIM_OK)
        return 0;
    if (rp->out.nomem)
        return fu_error_code_set(rp->err, FU_ERR_NOMEM, "out of memory");
    return fu_error_code_set(rp->err, FU_ERR_SOLVER, "the run from t = %.17g s of the recording: "
                        "%s", t0, e.msg);
}

/* The median spacing of the time stamps (the rows' spacing). */
static double median_spacing(const fu_ident_data *d, double *scratch)
{
    for (size_t k = 0; k + 1 < d->n; k++)
        scratch[k] = d->t[k + 1] - d->t[k];
    /* partial selection of the middle element */
    size_t lo = 0, hi = d->n - 2, mid = (d->n - 2) / 2;
    while (lo < hi) {
        const double pivot = scratch[(lo + hi) / 2];
        size_t a = lo, b = hi;
        while (a <= b) {
            while (scratch[a] < pivot) a++;
            while (scratch[b] > pivot) b--;
            if (a <= b) {
                const double tmp = scratch[a];
                scratch[a] = scratch[b];
                scratch[b] = tmp;
                a++;
                if (b == 0)
                    break;
                b--;
            }
        }
        if (mid <= b)
            hi = b;
        else if (mid >= a)
            lo = a;
        else
            break;
    }
    return scratch[mid];
}

static int open_loop(replay *rp, fu_replay_result *r)
{
    const fu_ident_data *d = rp->d;
    if (simulate(rp, r->first, d->t[d->n - 1]) != 0)
        return -1;
    r->n = d->n - r->first;
    r->sim = malloc(r->n * FU_REPLAY_COLS * sizeof *r->sim);
    if (r->sim == NULL)
        return fu_error_code_set(rp->err, FU_ERR_NOMEM, "out of memory");
    size_t at = 0, held = 0;
    for (size_t k = 0; k < r->n; k++) {
        const size_t j = r->first + k;
        double *row = r->sim + FU_REPLAY_COLS * k;
        row[0] = d->t[j];
        interpolate(&rp->out, d->t[j] - d->t[r->first], &at, row + 1);
        /* the input acting at sample j: the last one stamped (and
         * delayed) by then, as the run's table holds it */
        while (held + 1 < d->n && d->t[held + 1] + rp->delay <= d->t[j])
            held++;
        row[5] = d->tau == NULL ? 0.0
                 : d->t[held] + rp->delay <= d->t[j] ? d->tau[held] : d->tau[0];
        row[6] = fu_control_torque(&rp->sc->ctl, row[5],
                                   row[1 + FU_Y_PHIDOT]);
        err_count(&r->open, row[1 + FU_Y_PHI] - d->phi[j],
                  row[1 + FU_Y_THETA] - d->theta[j]);
    }
    return 0;
}

/* A turning point: time, value, +1 a maximum, -1 a minimum. */
typedef struct turn {
    double t, x;
    int kind;
} turn;

/* The turning points of x[k * stride], k < n, at times t[k * tstride]
 * with band b (furuta/replay.h) into out (room for n); returns how many. */
static size_t turning_points(size_t n, const double *t, size_t tstride,
                             const double *x, size_t stride, double b,
                             turn *out)
{
    size_t m = 0;
    int dir = 0;                 /* +1 rising (a maximum next), -1 falling */
    double ext = x[0], t0 = t[0], t1 = t[0];   /* the extreme, its plateau */
    for (size_t k = 1; k < n; k++) {
        const double v = x[k * stride], tk = t[k * tstride];
        if (dir == 0) {
            if (fabs(v - x[0]) > b)
                dir = v > x[0] ? 1 : -1;
            else
                continue;
            ext = v;
            t0 = t1 = tk;
            continue;
        }
        if (dir * (v - ext) > 0) {
            ext = v;
            t0 = t1 = tk;
        } else if (v == ext) {
            t1 = tk;
        } else if (dir * (ext - v) > b) {
            out[m++] = (turn){ 0.5 * (t0 + t1), ext, dir };
            dir = -dir;
            ext = v;
            t0 = t1 = tk;
        }
    }
    return m;
}

/* The value of x (samples at t, stride as above) at time tau: linear
 * between the neighbouring samples, held beyond the ends. */
static double value_at(size_t n, const double *t, size_t tstride,
                       const double *x, size_t stride, double tau)
{
    if (tau <= t[0])
        return x[0];
    size_t lo = 0, hi = n - 1;
    if (tau >= t[hi * tstride])
        return x[hi * stride];
    while (hi - lo > 1) {
        const size_t mid = lo + (hi - lo) / 2;
        if (t[mid * tstride] <= tau)
            lo = mid;
        else
            hi = mid;
    }
    const double ta = t[lo * tstride], tb = t[hi * tstride];
    const double s = (tau - ta) / (tb - ta);
    return x[lo * stride] + s * (x[hi * stride] - x[lo * stride]);
}

/* The turning points of the open loop against the recording's. */
static int compare_turns(replay *rp, fu_replay_result *r)
{
    const fu_ident_data *d = rp->d;
    const size_t n = r->n;
    const double *tm = d->t + r->first, *xm = d->theta + r->first;
    const double *ts = r->sim, *xs = r->sim + 3;
    r->tp_band = d->step > 0.0 ? 2.0 * d->step : FU_REPLAY_TP_BAND;
    turn *a = malloc(2 * n * sizeof *a);
    size_t *of_kind = malloc(n * sizeof *of_kind);
    r->tp = malloc(2 * n * 4 * sizeof *r->tp);
    if (a == NULL || of_kind == NULL || r->tp == NULL) {
        free(of_kind);
        free(a);
        return fu_error_code_set(rp->err, FU_ERR_NOMEM, "out of memory");
    }
    turn *b = a + n;
    const size_t na = turning_points(n, tm, 1, xm, 1, r->tp_band, a);
    const size_t nb = turning_points(n, ts, FU_REPLAY_COLS, xs,
                                     FU_REPLAY_COLS, r->tp_band, b);
    /* the k-th maximum (minimum) of each pairs with the other's k-th */
    size_t count_a[2] = { 0, 0 };
    for (size_t i = 0; i < na; i++)
        count_a[a[i].kind > 0]++;
    /* of_kind: the simulated minima's indices, then the maxima's */
    size_t nmin = 0;
    for (size_t j = 0; j < nb; j++)
        nmin += b[j].kind < 0;
    size_t fill[2] = { 0, nmin };
    for (size_t j = 0; j < nb; j++)
        of_kind[fill[b[j].kind > 0]++] = j;
    const size_t nkind[2] = { nmin, nb - nmin }, first[2] = { 0, nmin };
    size_t rank[2] = { 0, 0 };
    for (size_t i = 0; i < na; i++) {
        const int kind = a[i].kind > 0;
        const size_t want = rank[kind]++;
        double *row = r->tp + 4 * r->ntp++;
        row[0] = a[i].t;
        row[1] = a[i].x;
        row[2] = a[i].t;
        row[3] = value_at(n, ts, FU_REPLAY_COLS, xs, FU_REPLAY_COLS, a[i].t);
        if (want < nkind[kind]) {
            const turn *p = &b[of_kind[first[kind] + want]];
            row[2] = p->t;
            row[3] = p->x;
        }
    }
    rank[0] = rank[1] = 0;
    for (size_t j = 0; j < nb; j++) {
        const int kind = b[j].kind > 0;
        if (rank[kind]++ < count_a[kind])
            continue;
        double *row = r->tp + 4 * r->ntp++;
        row[0] = row[2] = b[j].t;
        row[1] = value_at(n, tm, 1, xm, 1, b[j].t);
        row[3] = b[j].x;
    }
    for (size_t k = 0; k < r->ntp; k++) {
        const double e = fabs(r->tp[4 * k + 3] - r->tp[4 * k + 1]);
        r->tp_max = fmax(r->tp_max, e);
        r->tp_ss += e * e;
    }
    free(of_kind);
    free(a);
    return 0;
}

/* k-step-ahead: runs of length h from the measured state, h apart. */
static int ahead(replay *rp, const fu_replay_result *r, double h,
                 fu_replay_err *e)
{
    const fu_ident_data *d = rp->d;
    const double slack = 1e-9 * h;
    size_t i = r->first;
    for (long j = 0;; j++) {
        const double target = d->t[r->first] + (double)j * h;
        while (i < d->n && (d->t[i] < target - slack || !rp->ok[i]))
            i++;
        if (i >= d->n || d->t[i] + h > d->t[d->n - 1] + slack)
            return 0;
        size_t m = i;
        while (m + 1 < d->n && d->t[m + 1] <= d->t[i] + h + slack)
            m++;
        if (m == i)
            continue;     /* h shorter than this sample's spacing */
        if (simulate(rp, i, d->t[m]) != 0)
            return -1;
        const double *last = rp->out.v + ROW * (rp->out.n - 1);
        err_count(e, last[1 + FU_Y_PHI] - d->phi[m],
                  last[1 + FU_Y_THETA] - d->theta[m]);
    }
}

int fu_replay_run(const fu_scenario *sc, const fu_ident_data *d,
                  const fu_replay_options *o, fu_replay_result *r,
                  fu_error *err)
{
    memset(r, 0, sizeof *r);
    /* the trimmed recording: a view of d's arrays */
    size_t lo = 0, hi = d->n;
    while (lo < d->n && d->t[lo] < d->t[0] + o->trim_start)
        lo++;
    while (hi > lo && d->t[hi - 1] > d->t[d->n - 1] - o->trim_end)
        hi--;
    fu_ident_data view = *d;
    view.n = hi - lo;
    view.t = d->t + lo;
    view.phi = d->phi + lo;
    view.theta = d->theta + lo;
    view.tau = d->tau ? d->tau + lo : NULL;
    replay rp = { .sc = sc, .d = &view, .delay = o->delay, .err = err };
    d = &view;
    int ok = 0;
    if (d->n < 2) {
        fu_error_set(err, "%zu samples%s cannot be replayed", d->n,
                     o->trim_start > 0 || o->trim_end > 0
                     ? " after trimming" : "");
        goto cleanup;
    }
    rp.t = malloc(d->n * sizeof *rp.t);
    rp.u = malloc(d->n * sizeof *rp.u);
    rp.ok = malloc(d->n);
    for (int j = 0; j < FU_NSTATE; j++)
        rp.est[j] = malloc(d->n * sizeof *rp.est[j]);
    if (!rp.t || !rp.u || !rp.ok || !rp.est[FU_Y_PHI] || !rp.est[FU_Y_PHIDOT]
        || !rp.est[FU_Y_THETA] || !rp.est[FU_Y_THETADOT]) {
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        goto cleanup;
    }
    const double w = FU_IDENT_DIFF_NU / o->cutoff;
    unsigned char *ok2 = (unsigned char *)rp.u;   /* scratch: theta's flags */
    if (fu_ident_smooth(d->n, d->t, d->phi, w, rp.est[FU_Y_PHI],
                        rp.est[FU_Y_PHIDOT], NULL, rp.ok) != 0
        || fu_ident_smooth(d->n, d->t, d->theta, w, rp.est[FU_Y_THETA],
                           rp.est[FU_Y_THETADOT], NULL, ok2) != 0) {
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        goto cleanup;
    }
    r->first = d->n;
    for (size_t k = 0; k < d->n; k++) {
        rp.ok[k] = rp.ok[k] && ok2[k];
        if (rp.ok[k] && r->first == d->n)
            r->first = k;
    }
    if (r->first == d->n) {
        fu_error_set(err, "no sample has a rate estimate: the recording "
                     "(%.6g s) is too short or too sparse for a fit over "
                     "+-%.6g s (cutoff %.6g Hz)", d->t[d->n - 1] - d->t[0],
                     w, o->cutoff);
        goto cleanup;
    }
    for (int j = 0; j < FU_NSTATE; j++)
        r->y0[j] = rp.est[j][r->first];
    rp.dt = median_spacing(d, rp.t);
    if (open_loop(&rp, r) != 0 || compare_turns(&rp, r) != 0)
        goto cleanup;
    for (int k = 0; k < o->nhorizons; k++)
        if (ahead(&rp, r, o->horizon[k], &r->horizon[k]) != 0)
            goto cleanup;
    r->first += lo;
    ok = 1;
cleanup:
    free(rp.out.v);
    for (int j = FU_NSTATE - 1; j >= 0; j--)
        free(rp.est[j]);
    free(rp.ok);
    free(rp.u);
    free(rp.t);
    if (!ok)
        fu_replay_result_free(r);
    return ok ? 0 : -1;
}

void fu_replay_result_free(fu_replay_result *r)
{
    free(r->sim);
    r->sim = NULL;
    r->n = 0;
    free(r->tp);
    r->tp = NULL;
    r->ntp = 0;
}
