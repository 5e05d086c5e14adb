/* Controllers and the actuator (see furuta/control.h). */
#include "furuta/control.h"

#include <math.h>
#include <string.h>

static const double pi = 3.14159265358979323846;

enum { Y_PHI, Y_PHIDOT, Y_THETA, Y_THETADOT };

/* The root functions a controller state watches, in the order of g[]. */
typedef enum root_kind {
    R_SAT_HI_RISE,   /* unsaturated: u_raw rises to +limit */
    R_SAT_LO_FALL,   /* unsaturated: u_raw falls to -limit */
    R_SAT_HI_FALL,   /* at +limit: u_raw falls back below it */
    R_SAT_LO_RISE,   /* at -limit: u_raw rises back above it */
    R_WRAP_UP,       /* the angle error rises to +pi */
    R_WRAP_DOWN,     /* the angle error falls to -pi */
    R_SIGN,          /* swing-up: gamma thetadot cos theta changes sign */
    R_CATCH          /* swing-up: |theta| falls to catch_angle */
} root_kind;

static int is_sampled(const fu_control *c, const fu_ctl_state *st)
{
    return st->law == FU_LAW_FEEDBACK && c->period > 0;
}

int fu_control_sampled(const fu_control *c, const fu_ctl_state *st)
{
    return is_sampled(c, st);
}

static double theta0(const fu_control *c)
{
    return c->about == FU_ABOUT_HANGING ? pi : 0.0;
}

/* The wrap count that puts theta - theta0 - 2 pi wrap in (-pi, pi]. */
static long nearest_wrap(const fu_control *c, double theta)
{
    return (long)ceil((theta - theta0(c) - pi) / (2.0 * pi));
}

static double angle_error(const fu_control *c, long wrap, double theta)
{
    return theta - theta0(c) - 2.0 * pi * (double)wrap;
}

/* eq. (36): u = -L (x - x0), x0 = (0, 0, theta0, 0) */
static double feedback(const fu_control *c, long wrap, const double y[4])
{
    return -(c->L[0] * y[Y_PHI] + c->L[1] * y[Y_PHIDOT]
             + c->L[2] * angle_error(c, wrap, y[Y_THETA])
             + c->L[3] * y[Y_THETADOT]);
}

double fu_control_pendulum_energy(const fu_params *p, const double y[4])
{
    return 0.5 * p->beta * y[Y_THETADOT] * y[Y_THETADOT]
           + p->delta * (cos(y[Y_THETA]) - 1.0);
}

/* Åström & Furuta: the pendulum's energy E_p changes at the rate
 * -gamma thetadot cos(theta) phiddot (second row of (18)), so pushing the
 * arm with u ~ E_p sgn(gamma thetadot cos theta) drives E_p to 0, the
 * energy of the upright pendulum at rest. */
static double pump_direction(const fu_params *p, const double y[4])
{
    return p->gamma * y[Y_THETADOT] * cos(y[Y_THETA]);
}

static double u_raw(const fu_control *c, const fu_ctl_state *st,
                    const fu_params *p, double u_open, const double y[4])
{
    switch (st->law) {
    case FU_LAW_OPEN:
        return u_open;
    case FU_LAW_FEEDBACK:
        return c->period > 0 ? st->held : feedback(c, st->wrap, y);
    case FU_LAW_SWINGUP:
        return c->gain * fu_control_pendulum_energy(p, y) * st->sign;
    }
    return 0.0;
}

static double clamp(double u, double limit)
{
    return limit > 0 ? fmax(-limit, fmin(u, limit)) : u;
}

double fu_control_u(const fu_control *c, const fu_ctl_state *st,
                    const fu_params *p, double u_open, const double y[4])
{
    if (st->sat != 0)
        return st->sat * c->limit;
    return u_raw(c, st, p, u_open, y);
}

double fu_control_torque(const fu_control *c, double u, double phidot)
{
    if (c->R_m > 0)
        return c->k_t * (u - c->k_m * phidot) / c->R_m;
    return u;
}

void fu_control_resaturate(const fu_control *c, fu_ctl_state *st,
                           const fu_params *p, double u_open,
                           const double y[4])
{
    st->sat = 0;
    if (c->limit > 0 && !is_sampled(c, st)) {
        const double u = u_raw(c, st, p, u_open, y);
        st->sat = u > c->limit ? 1 : u < -c->limit ? -1 : 0;
    }
}

void fu_control_sample(const fu_control *c, fu_ctl_state *st, long k,
                       const double y[4])
{
    st->sample = k;
    st->held = clamp(feedback(c, nearest_wrap(c, y[Y_THETA]), y), c->limit);
}

double fu_control_sample_time(const fu_control *c, long k)
{
    return (double)k * c->period;
}

static void enter_feedback(const fu_control *c, fu_ctl_state *st,
                           const fu_params *p, double u_open,
                           const double y[4])
{
    st->law = FU_LAW_FEEDBACK;
    st->wrap = nearest_wrap(c, y[Y_THETA]);
    if (c->period > 0)
        fu_control_sample(c, st, st->sample, y);
    fu_control_resaturate(c, st, p, u_open, y);
}

void fu_control_init(const fu_control *c, fu_ctl_state *st,
                     const fu_params *p, const double y[4], double u_open)
{
    memset(st, 0, sizeof *st);
    st->law = c->law;
    st->wrap = nearest_wrap(c, y[Y_THETA]);
    /* at rest the direction is 0: push either way to get going */
    st->sign = pump_direction(p, y) < 0 ? -1 : 1;
    if (is_sampled(c, st))
        fu_control_sample(c, st, 0, y);
    fu_control_resaturate(c, st, p, u_open, y);
}

static int root_plan(const fu_control *c, const fu_ctl_state *st,
                     root_kind kind[FU_CONTROL_MAX_ROOTS])
{
    int n = 0;
    if (c->limit > 0 && !is_sampled(c, st)) {
        if (st->sat == 0) {
            kind[n++] = R_SAT_HI_RISE;
            kind[n++] = R_SAT_LO_FALL;
        } else {
            kind[n++] = st->sat > 0 ? R_SAT_HI_FALL : R_SAT_LO_RISE;
        }
    }
    if (st->law == FU_LAW_FEEDBACK && !is_sampled(c, st)) {
        kind[n++] = R_WRAP_UP;
        kind[n++] = R_WRAP_DOWN;
    }
    if (st->law == FU_LAW_SWINGUP) {
        kind[n++] = R_SIGN;
        kind[n++] = R_CATCH;
    }
    return n;
}

int fu_control_nroots(const fu_control *c, const fu_ctl_state *st)
{
    root_kind kind[FU_CONTROL_MAX_ROOTS];
    return root_plan(c, st, kind);
}

void fu_control_roots(const fu_control *c, const fu_ctl_state *st,
                      const fu_params *p, double u_open, const double y[4],
                      double *g)
{
    root_kind kind[FU_CONTROL_MAX_ROOTS];
    const int n = root_plan(c, st, kind);
    for (int i = 0; i < n; i++) {
        switch (kind[i]) {
        case R_SAT_HI_RISE:
        case R_SAT_HI_FALL:
            g[i] = (u_raw(c, st, p, u_open, y) - c->limit) / c->limit;
            break;
        case R_SAT_LO_FALL:
        case R_SAT_LO_RISE:
            g[i] = (u_raw(c, st, p, u_open, y) + c->limit) / c->limit;
            break;
        case R_WRAP_UP:
            g[i] = (angle_error(c, st->wrap, y[Y_THETA]) - pi) / pi;
            break;
        case R_WRAP_DOWN:
            g[i] = (angle_error(c, st->wrap, y[Y_THETA]) + pi) / pi;
            break;
        case R_SIGN:
            g[i] = pump_direction(p, y)
                   / (fabs(p->gamma) * sqrt(p->delta / p->beta));
            break;
        case R_CATCH:
            g[i] = cos(y[Y_THETA]) - cos(c->catch_angle);
            break;
        }
    }
}

void fu_control_root_dirs(const fu_control *c, const fu_ctl_state *st,
                          int *dir)
{
    root_kind kind[FU_CONTROL_MAX_ROOTS];
    const int n = root_plan(c, st, kind);
    for (int i = 0; i < n; i++) {
        switch (kind[i]) {
        case R_SAT_HI_RISE: dir[i] = +1; break;
        case R_SAT_LO_FALL: dir[i] = -1; break;
        case R_SAT_HI_FALL: dir[i] = -1; break;
        case R_SAT_LO_RISE: dir[i] = +1; break;
        case R_WRAP_UP: dir[i] = +1; break;
        case R_WRAP_DOWN: dir[i] = -1; break;
        case R_SIGN: dir[i] = st->sign > 0 ? -1 : +1; break;
        case R_CATCH: dir[i] = +1; break;
        }
    }
}

fu_ctl_cause fu_control_switch(const fu_control *c, fu_ctl_state *st,
                               const fu_params *p, int which, double u_open,
                               const double y[4])
{
    root_kind kind[FU_CONTROL_MAX_ROOTS];
    const int n = root_plan(c, st, kind);
    if (which < 0 || which >= n)
        return FU_CTL_NONE;
    const int was_sat = st->sat;
    switch (kind[which]) {
    case R_SAT_HI_RISE:
        st->sat = 1;
        return FU_CTL_SATURATE;
    case R_SAT_LO_FALL:
        st->sat = -1;
        return FU_CTL_SATURATE;
    case R_SAT_HI_FALL:
    case R_SAT_LO_RISE:
        st->sat = 0;
        return FU_CTL_DESATURATE;
    case R_WRAP_UP:
    case R_WRAP_DOWN:
        /* u_raw jumps by 2 pi l_theta: saturation decided afresh */
        st->wrap += kind[which] == R_WRAP_UP ? 1 : -1;
        break;
    case R_SIGN:
        st->sign = -st->sign;
        break;
    case R_CATCH:
        enter_feedback(c, st, p, u_open, y);
        return FU_CTL_CATCH;
    }
    fu_control_resaturate(c, st, p, u_open, y);
    if (st->sat == was_sat)
        return FU_CTL_NONE;
    return st->sat != 0 ? FU_CTL_SATURATE : FU_CTL_DESATURATE;
}

static const char *const about_names[] = {
    [FU_ABOUT_UPRIGHT] = "upright",
    [FU_ABOUT_HANGING] = "hanging",
};

const char *fu_control_about_name(fu_about a)
{
    return about_names[a];
}

int fu_control_about_parse(const char *name, fu_about *out)
{
    for (size_t i = 0; i < sizeof about_names / sizeof about_names[0]; i++) {
        if (strcmp(name, about_names[i]) == 0) {
            *out = (fu_about)i;
            return 0;
        }
    }
    return -1;
}

static const char *const cause_names[] = {
    [FU_CTL_NONE] = "none",
    [FU_CTL_SATURATE] = "saturate",
    [FU_CTL_DESATURATE] = "desaturate",
    [FU_CTL_CATCH] = "catch",
};

const char *fu_control_cause_name(fu_ctl_cause c)
{
    return cause_names[c];
}
