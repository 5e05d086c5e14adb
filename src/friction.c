/* Friction on the arm joint and its hybrid modes (see furuta/friction.h).
 *
 * coulomb and stiction share one mechanism: three modes (FORWARD, BACKWARD,
 * STUCK) switched where phidot reaches 0 or the sticking torque reaches the
 * breakaway level; coulomb breaks away at tau_c. karnopp (eq. 43)
 * switches at the band edges |phidot| = phidot_eps, where it may slide along
 * the edge, and, inside the band, where |tau_u| crosses tau_s.
 *
 * Every switch on a velocity surface (phidot = 0, phidot = +-eps) is decided
 * the same way: phiddot is affine in the friction torque F, positive exactly
 * when F < F_hold, the friction that would hold phiddot = 0 (see
 * hold_friction). Comparing F_hold with the friction on each side of the
 * surface tells whether the arm crosses, stays (sticks, or slides), or
 * turns back.
 *
 * The pendulum joint (coulomb, stiction) has the arm's three modes, derived
 * below ("the pendulum joint"); a joint's switch re-decides a stuck other
 * joint (settle), whose constraint torque jumps with it, and karnopp's arm
 * on a band edge, whose holding friction does (arm_edge_decides). */
#include "furuta/friction.h"

#include <math.h>
#include <string.h>

#include "names.h"

static int is_exact(const fu_friction *fr)
{
    return fr->model == FU_FRICTION_COULOMB || fr->model == FU_FRICTION_STICTION;
}

int fu_friction_pend_exact(const fu_friction *frp)
{
    return frp != NULL && is_exact(frp);
}

/* The pendulum's friction torque F_p while slipping (or smooth) in mode
 * pm: tau_theta = -F_p (eq. 23, nothing drives the pendulum joint). */
static double pend_slip_friction(const fu_forces *f, fu_mode pm,
                                 double thetadot)
{
    const double viscous = f->b_theta * thetadot;
    if (pm == FU_MODE_FORWARD)
        return f->frp->tau_c + viscous;
    if (pm == FU_MODE_BACKWARD)
        return -f->frp->tau_c + viscous;
    return viscous;
}

/* tau_theta with the pendulum not stuck (STUCK: see pend_stick_torque). */
static double tau_theta_of(const fu_forces *f, const double y[4])
{
    if (f->pend == FU_MODE_SMOOTH)
        return -f->b_theta * y[FU_Y_THETADOT];
    return -pend_slip_friction(f, f->pend, y[FU_Y_THETADOT]);
}

/* The friction torque that holds phiddot = 0 at y (at phidot = 0: the
 * sticking torque tau_stick of MODEL.md). With the pendulum stuck, row 1
 * of (18) is (alpha + beta s^2) phiddot = tau_u - F (eq. S1 below): the
 * arm's hold friction is tau_u at any phidot. */
static double hold_friction(const fu_forces *f, const double y[4])
{
    if (f->pend == FU_MODE_STUCK)
        return f->tau_u;
    if (y[FU_Y_PHIDOT] == 0.0)
        return fu_model_stick_torque(f->p, y[FU_Y_THETA], y[FU_Y_THETADOT],
                                     f->tau_u, tau_theta_of(f, y));
    return f->tau_u - fu_model_hold_torque(f->p, y[FU_Y_PHIDOT],
                                           y[FU_Y_THETA], y[FU_Y_THETADOT],
                                           tau_theta_of(f, y));
}

/* The level |tau_stick| must reach to break away: coulomb uses tau_c
 * whatever tau_s holds. */
static double breakaway_level(const fu_friction *fr)
{
    return fr->model == FU_FRICTION_COULOMB ? fr->tau_c : fr->tau_s;
}

/* Root functions are divided by these so that they are of order one. */
static double torque_scale(const fu_forces *f)
{
    const double level = f->fr->model == FU_FRICTION_KARNOPP
                         ? f->fr->tau_s : breakaway_level(f->fr);
    return level > 0 ? level : f->p->delta;
}

static double velocity_scale(const fu_forces *f)
{
    return sqrt(f->p->delta / f->p->beta);
}

/* karnopp: the friction inside the band, eq. (43) */
static double band_friction(const fu_forces *f)
{
    return fmax(-f->fr->tau_s, fmin(f->tau_u, f->fr->tau_s));
}

/* karnopp: the friction just outside the band edge on side `side` (+-1) */
static double outside_friction(const fu_forces *f, int side)
{
    return side * (f->fr->tau_c + f->fr->tau_v * f->fr->phidot_eps);
}

static fu_mode band_mode(const fu_forces *f)
{
    if (f->tau_u >= f->fr->tau_s)
        return FU_MODE_BAND_PUSH_FWD;
    if (f->tau_u <= -f->fr->tau_s)
        return FU_MODE_BAND_PUSH_BWD;
    return FU_MODE_BAND_HOLD;
}

/* At phidot == 0: stuck if the sticking torque is within the static limit,
 * else slipping the way it pushes. `strict` decides the case |tau_stick| ==
 * tau_s: at the start of a run it breaks away (a root function exactly zero
 * at the initial time is inactive in CVODE, so sticking there would miss the
 * breakaway); when slipping comes to rest it sticks, as MODEL.md says. */
static fu_mode rest_mode(const fu_forces *f, const double y[4], int strict)
{
    const double ts = hold_friction(f, y);
    const double lim = breakaway_level(f->fr);
    if (strict ? fabs(ts) < lim : fabs(ts) <= lim)
        return FU_MODE_STUCK;
    return ts > 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
}

/* karnopp, on the band edge phidot = side*eps (y[1] already set there):
 * into the band, out of it, or sliding along it. `from_inside` breaks the
 * tie where both sides lead away from the edge (only at a tangency). */
static fu_mode edge_mode(const fu_forces *f, const double y[4], int side,
                         int from_inside)
{
    const double hold = hold_friction(f, y);
    const double in = band_friction(f), out = outside_friction(f, side);
    /* with side = +1, phiddot > 0 iff F < hold; mirror for side = -1 */
    const int goes_out = side > 0 ? hold >= out : hold <= out;
    const int goes_in = side > 0 ? hold <= in : hold >= in;
    const fu_mode slip = side > 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
    if (goes_out && goes_in)
        return from_inside ? slip : band_mode(f);
    if (goes_out)
        return slip;
    if (goes_in)
        return band_mode(f);
    return side > 0 ? FU_MODE_EDGE_FWD : FU_MODE_EDGE_BWD;
}

fu_mode fu_friction_initial_mode(const fu_forces *f, const double y[4])
{
    const double v = y[FU_Y_PHIDOT], eps = f->fr->phidot_eps;
    switch (f->fr->model) {
    case FU_FRICTION_NONE:
    case FU_FRICTION_VISCOUS:
        return FU_MODE_SMOOTH;
    case FU_FRICTION_COULOMB:
    case FU_FRICTION_STICTION:
        if (v > 0)
            return FU_MODE_FORWARD;
        if (v < 0)
            return FU_MODE_BACKWARD;
        return rest_mode(f, y, 1);
    case FU_FRICTION_KARNOPP:
        if (v == eps || v == -eps)
            return edge_mode(f, y, v > 0 ? 1 : -1, 1);
        if (v > eps)
            return FU_MODE_FORWARD;
        if (v < -eps)
            return FU_MODE_BACKWARD;
        return band_mode(f);
    }
    return FU_MODE_SMOOTH;
}

double fu_friction_torque(const fu_forces *f, fu_mode m, const double y[4])
{
    const fu_friction *fr = f->fr;
    const double v = y[FU_Y_PHIDOT];
    switch (m) {
    case FU_MODE_SMOOTH:
        return fr->model == FU_FRICTION_VISCOUS ? fr->tau_v * v : 0.0;
    case FU_MODE_FORWARD:   /* eq. (42) */
        return fr->tau_c + fr->tau_v * v;
    case FU_MODE_BACKWARD:
        return -fr->tau_c + fr->tau_v * v;
    case FU_MODE_STUCK:
    case FU_MODE_EDGE_FWD:
    case FU_MODE_EDGE_BWD:
        return hold_friction(f, y);
    case FU_MODE_BAND_HOLD:  /* eq. (43): cancels the applied torque */
        return f->tau_u;
    case FU_MODE_BAND_PUSH_FWD:
        return fr->tau_s;
    case FU_MODE_BAND_PUSH_BWD:
        return -fr->tau_s;
    }
    return 0.0;
}

static double pend_stuck_phiddot(const fu_forces *f, fu_mode arm,
                                 const double y[4], double sin_theta);

void fu_friction_rhs(const fu_forces *f, fu_mode m, const double y[4],
                     double ydot[4])
{
    ydot[FU_Y_PHI] = y[FU_Y_PHIDOT];
    ydot[FU_Y_THETA] = y[FU_Y_THETADOT];
    if (f->pend == FU_MODE_STUCK) {   /* eq. (S1): the arm moves alone */
        ydot[FU_Y_PHIDOT] = pend_stuck_phiddot(f, m, y, sin(y[FU_Y_THETA]));
        ydot[FU_Y_THETADOT] = 0.0;
        return;
    }
    const double tau_theta = tau_theta_of(f, y);
    if (m == FU_MODE_STUCK) {
        ydot[FU_Y_PHIDOT] = 0.0;
        ydot[FU_Y_THETADOT] = fu_model_stuck_thetaddot(f->p, y[FU_Y_THETA],
                                                       tau_theta);
        return;
    }
    const double tau_phi = f->tau_u - fu_friction_torque(f, m, y);   /* eq. (23) */
    fu_model_accel(f->p, y[FU_Y_PHIDOT], y[FU_Y_THETA], y[FU_Y_THETADOT],
                   tau_phi, tau_theta, &ydot[FU_Y_PHIDOT],
                   &ydot[FU_Y_THETADOT]);
    if (m == FU_MODE_EDGE_FWD || m == FU_MODE_EDGE_BWD)
        ydot[FU_Y_PHIDOT] = 0.0;   /* held exactly; the formula rounds */
}

int fu_friction_nroots(const fu_friction *fr, fu_mode m)
{
    (void)fr;
    switch (m) {
    case FU_MODE_SMOOTH:
        return 0;
    case FU_MODE_FORWARD:
    case FU_MODE_BACKWARD:
        return 1;
    case FU_MODE_STUCK:         /* |tau_stick| reaches tau_s */
    case FU_MODE_EDGE_FWD:      /* the hold friction leaves (in, out) */
    case FU_MODE_EDGE_BWD:
        return 2;
    case FU_MODE_BAND_HOLD:     /* both band edges, both torque limits */
        return 4;
    case FU_MODE_BAND_PUSH_FWD: /* both band edges, the limit it pushes at */
    case FU_MODE_BAND_PUSH_BWD:
        return 3;
    }
    return 0;
}

void fu_friction_roots(const fu_forces *f, fu_mode m, const double y[4],
                       double *g)
{
    const double v = y[FU_Y_PHIDOT], eps = f->fr->phidot_eps;
    const double ts = torque_scale(f);
    switch (m) {
    case FU_MODE_SMOOTH:
        return;
    case FU_MODE_FORWARD:
        g[0] = is_exact(f->fr) ? v / velocity_scale(f) : (v - eps) / eps;
        return;
    case FU_MODE_BACKWARD:
        g[0] = is_exact(f->fr) ? v / velocity_scale(f) : (v + eps) / eps;
        return;
    case FU_MODE_STUCK: {
        const double hold = hold_friction(f, y), lim = breakaway_level(f->fr);
        g[0] = (hold - lim) / ts;
        g[1] = (hold + lim) / ts;
        return;
    }
    case FU_MODE_EDGE_FWD:
    case FU_MODE_EDGE_BWD: {
        const double hold = hold_friction(f, y);
        const int side = m == FU_MODE_EDGE_FWD ? 1 : -1;
        g[0] = (hold - band_friction(f)) / ts;
        g[1] = (hold - outside_friction(f, side)) / ts;
        return;
    }
    case FU_MODE_BAND_HOLD:
    case FU_MODE_BAND_PUSH_FWD:
    case FU_MODE_BAND_PUSH_BWD:
        g[0] = (v - eps) / eps;
        g[1] = (v + eps) / eps;
        if (m == FU_MODE_BAND_PUSH_BWD) {
            g[2] = (f->tau_u + f->fr->tau_s) / ts;
            return;
        }
        g[2] = (f->tau_u - f->fr->tau_s) / ts;
        if (m == FU_MODE_BAND_HOLD)
            g[3] = (f->tau_u + f->fr->tau_s) / ts;
        return;
    }
}

void fu_friction_root_dirs(const fu_friction *fr, fu_mode m, int *dir)
{
    (void)fr;
    switch (m) {
    case FU_MODE_SMOOTH:
        return;
    case FU_MODE_FORWARD:     /* phidot falls to 0 (or to the band) */
        dir[0] = -1;
        return;
    case FU_MODE_BACKWARD:
        dir[0] = +1;
        return;
    case FU_MODE_STUCK:       /* |tau_stick| rises to tau_s */
        dir[0] = +1;
        dir[1] = -1;
        return;
    case FU_MODE_EDGE_FWD:    /* hold falls to the band's friction, or */
        dir[0] = -1;          /* rises to the friction outside */
        dir[1] = +1;
        return;
    case FU_MODE_EDGE_BWD:
        dir[0] = +1;
        dir[1] = -1;
        return;
    case FU_MODE_BAND_HOLD:   /* leaves the band; |tau_u| rises to tau_s */
        dir[0] = +1;
        dir[1] = -1;
        dir[2] = +1;
        dir[3] = -1;
        return;
    case FU_MODE_BAND_PUSH_FWD:   /* tau_u falls back below tau_s */
        dir[0] = +1;
        dir[1] = -1;
        dir[2] = -1;
        return;
    case FU_MODE_BAND_PUSH_BWD:   /* tau_u rises back above -tau_s */
        dir[0] = +1;
        dir[1] = -1;
        dir[2] = +1;
        return;
    }
}

/* Slipping, phidot reached 0: stick, reverse, or (a graze) slip on. */
static fu_mode slip_ends(const fu_forces *f, fu_mode m, double y[4],
                         fu_cause *cause)
{
    y[FU_Y_PHIDOT] = 0.0;
    const fu_mode next = rest_mode(f, y, 0);
    if (next == FU_MODE_STUCK)
        *cause = FU_CAUSE_STICK;
    else if (next != m)
        *cause = FU_CAUSE_REVERSAL;
    return next;
}

static int is_band(fu_mode m)
{
    return m == FU_MODE_BAND_HOLD || m == FU_MODE_BAND_PUSH_FWD
           || m == FU_MODE_BAND_PUSH_BWD;
}

static int is_edge(fu_mode m)
{
    return m == FU_MODE_EDGE_FWD || m == FU_MODE_EDGE_BWD;
}

static int is_slip(fu_mode m)
{
    return m == FU_MODE_FORWARD || m == FU_MODE_BACKWARD;
}

/* The cause of a karnopp switch from mode a to mode b at a band edge. */
static fu_cause edge_cause(fu_mode a, fu_mode b)
{
    if (a == b)
        return FU_CAUSE_NONE;
    if (is_edge(b))
        return FU_CAUSE_SLIDE;
    if (is_slip(b))
        return is_edge(a) ? FU_CAUSE_SLIDE_END
               : is_band(a) ? FU_CAUSE_BAND_EXIT : FU_CAUSE_NONE;
    return FU_CAUSE_BAND_ENTER;
}

/* karnopp: the arm reached the band edge on `side`, from inside or not. */
static fu_mode reach_edge(const fu_forces *f, fu_mode m, double y[4],
                          int side, int from_inside, fu_cause *cause)
{
    y[FU_Y_PHIDOT] = side * f->fr->phidot_eps;
    const fu_mode next = edge_mode(f, y, side, from_inside);
    *cause = edge_cause(m, next);
    return next;
}

fu_mode fu_friction_switch(const fu_forces *f, fu_mode m, int which,
                           double y[4], fu_cause *cause)
{
    *cause = FU_CAUSE_NONE;
    switch (m) {
    case FU_MODE_SMOOTH:
        return m;
    case FU_MODE_FORWARD:
    case FU_MODE_BACKWARD:
        if (is_exact(f->fr))
            return slip_ends(f, m, y, cause);
        return reach_edge(f, m, y, m == FU_MODE_FORWARD ? 1 : -1, 0, cause);
    case FU_MODE_STUCK:
        *cause = FU_CAUSE_BREAKAWAY;
        return which == 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
    case FU_MODE_EDGE_FWD:
    case FU_MODE_EDGE_BWD: {
        const fu_mode next = which == 0 ? band_mode(f)
                             : m == FU_MODE_EDGE_FWD ? FU_MODE_FORWARD
                                                     : FU_MODE_BACKWARD;
        *cause = edge_cause(m, next);
        return next;
    }
    case FU_MODE_BAND_HOLD:
    case FU_MODE_BAND_PUSH_FWD:
    case FU_MODE_BAND_PUSH_BWD:
        if (which == 0 || which == 1)
            return reach_edge(f, m, y, which == 0 ? 1 : -1, 1, cause);
        if (m != FU_MODE_BAND_HOLD) {
            *cause = FU_CAUSE_BAND_HOLD;
            return FU_MODE_BAND_HOLD;
        }
        *cause = FU_CAUSE_BAND_PUSH;
        return which == 2 ? FU_MODE_BAND_PUSH_FWD : FU_MODE_BAND_PUSH_BWD;
    }
    return m;
}

fu_mode fu_friction_restart(const fu_forces *f, fu_mode m, const double y[4],
                            fu_cause *cause)
{
    const fu_mode next = fu_friction_initial_mode(f, y);
    *cause = FU_CAUSE_NONE;
    if (next == m)
        return m;
    if (next == FU_MODE_STUCK)
        *cause = FU_CAUSE_STICK;
    else if (m == FU_MODE_STUCK)
        *cause = FU_CAUSE_BREAKAWAY;
    else if (is_band(m) && is_band(next))
        *cause = next == FU_MODE_BAND_HOLD ? FU_CAUSE_BAND_HOLD
                                           : FU_CAUSE_BAND_PUSH;
    else if (f->fr->model == FU_FRICTION_KARNOPP)
        *cause = edge_cause(m, next);
    else
        *cause = FU_CAUSE_REVERSAL;
    return next;
}

/* ---- the pendulum joint ------------------------------------------------
 * Its friction torque F_p enters as tau_theta = -F_p. Slipping (eq. 42 on
 * the pendulum joint): F_p = +-tau_c + b_theta thetadot. Stuck, thetadot =
 * thetaddot = 0: in eq. (18), D qddot + C qdot + G = tau (general in
 * beta_s, see model.c), every entry of C carries thetadot except
 * C21 = -beta_s c s phidot (s = sin(theta), c = cos(theta)), so the rows are
 *     (alpha + beta_s s^2) phiddot = tau_phi = tau_u - F_a           (S1)
 *     gamma c phiddot - beta_s c s phidot^2 - delta s = -F_p          (S2)
 * The arm moves alone by (S1), and the constraint torque that holds the
 * pendulum is, from (S2),
 *     F_p = delta s + beta_s c s phidot^2 - gamma c phiddot.          (S3)
 * (Check: eq. (24)'s thetaddot numerator at thetadot = 0 is
 * (alpha + beta_s s^2)(beta_s c s phidot^2 + delta s + tau_theta)
 * - gamma c tau_phi, which (S1) and tau_theta = -(S3) make 0.)
 * Both joints stuck, phidot = phiddot = 0 as well: the whole rig at rest,
 * and (S1), (S2) give
 *     F_a = tau_u,  F_p = delta s.                                   (S4)
 * With the arm stuck and the pendulum slipping, the arm's constraint torque
 * is MODEL.md's tau_stick with tau_theta = -F_p.
 * As for the arm, thetaddot is affine in F_p with a negative slope (minus
 * the (2,2) entry of D^-1, or -1/beta with the arm held) and vanishes at (S3):
 * at thetadot = 0, thetaddot > 0 exactly when F_p < (S3). So the pendulum
 * sticks when |(S3)| <= its breakaway level, and breaks away when |(S3)|
 * reaches it, in the direction of (S3). */

static double pend_level(const fu_forces *f)
{
    return breakaway_level(f->frp);
}

static double pend_torque_scale(const fu_forces *f)
{
    const double level = pend_level(f);
    return level > 0 ? level : f->p->delta;
}

/* the arm's inertia about the vertical axis, D11 */
static double arm_inertia(const fu_params *p, double sin_theta)
{
    return p->alpha + p->beta_s * sin_theta * sin_theta;
}

/* phiddot with the pendulum stuck, eq. (S1); 0 when the arm is held too
 * (stuck, or on karnopp's band edge). */
static double pend_stuck_phiddot(const fu_forces *f, fu_mode arm,
                                 const double y[4], double sin_theta)
{
    if (arm == FU_MODE_STUCK || arm == FU_MODE_EDGE_FWD
        || arm == FU_MODE_EDGE_BWD)
        return 0.0;
    fu_forces held = *f;
    held.pend = FU_MODE_STUCK;
    const double tau_phi = f->tau_u - fu_friction_torque(&held, arm, y);
    return tau_phi / arm_inertia(f->p, sin_theta);
}

/* The constraint torque that holds the pendulum, eq. (S3) ((S4) with the
 * arm stuck too). */
static double pend_stick_torque(const fu_forces *f, fu_mode arm,
                                const double y[4])
{
    const fu_params *p = f->p;
    const double s = sin(y[FU_Y_THETA]), c = cos(y[FU_Y_THETA]);
    const double phidot = y[FU_Y_PHIDOT];
    const double phiddot = pend_stuck_phiddot(f, arm, y, s);
    return p->delta * s + p->beta_s * c * s * phidot * phidot
           - p->gamma * c * phiddot;
}

double fu_friction_pend_torque(const fu_forces *f, fu_mode arm,
                               const double y[4])
{
    if (f->pend == FU_MODE_STUCK)
        return pend_stick_torque(f, arm, y);
    return pend_slip_friction(f, f->pend, y[FU_Y_THETADOT]);
}

int fu_friction_pend_nroots(fu_mode pm)
{
    switch (pm) {
    case FU_MODE_FORWARD:
    case FU_MODE_BACKWARD:
        return 1;
    case FU_MODE_STUCK:
        return 2;
    default:
        return 0;
    }
}

void fu_friction_pend_roots(const fu_forces *f, fu_mode arm, const double y[4],
                            double *g)
{
    switch (f->pend) {
    case FU_MODE_FORWARD:    /* thetadot reaches 0 */
    case FU_MODE_BACKWARD:
        g[0] = y[FU_Y_THETADOT] / velocity_scale(f);
        return;
    case FU_MODE_STUCK: {    /* |F_p| reaches the breakaway level */
        const double hold = pend_stick_torque(f, arm, y), lim = pend_level(f);
        const double ts = pend_torque_scale(f);
        g[0] = (hold - lim) / ts;
        g[1] = (hold + lim) / ts;
        return;
    }
    default:
        return;
    }
}

void fu_friction_pend_root_dirs(fu_mode pm, int *dir)
{
    switch (pm) {
    case FU_MODE_FORWARD:
        dir[0] = -1;
        return;
    case FU_MODE_BACKWARD:
        dir[0] = +1;
        return;
    case FU_MODE_STUCK:
        dir[0] = +1;
        dir[1] = -1;
        return;
    default:
        return;
    }
}

/* |F| beyond the breakaway level: strictly (a decision at a restart, where
 * a root function exactly at 0 would be inactive), or at or beyond it. */
static int beyond(double F, double level, int strict)
{
    return strict ? !(fabs(F) < level) : !(fabs(F) <= level);
}

static fu_mode slip_way(double F)
{
    return F > 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
}

/* The stuck arm's decision with the pendulum in pend: 1 if it breaks. */
static int arm_breaks(const fu_forces *f, const double y[4], fu_mode *arm,
                      fu_mode pend, int strict)
{
    fu_forces g = *f;
    g.pend = pend;
    const double F = hold_friction(&g, y);
    if (*arm != FU_MODE_STUCK || !beyond(F, breakaway_level(f->fr), strict))
        return 0;
    *arm = slip_way(F);
    return 1;
}

/* The stuck pendulum's decision with the arm in arm: 1 if it breaks. */
static int pend_breaks(const fu_forces *f, const double y[4], fu_mode arm,
                       fu_mode *pend, int strict)
{
    fu_forces g = *f;
    g.pend = *pend;
    const double F = pend_stick_torque(&g, arm, y);
    if (*pend != FU_MODE_STUCK || !beyond(F, pend_level(f), strict))
        return 0;
    *pend = slip_way(F);
    return 1;
}

/* karnopp's arm on a band edge, decided again with the pendulum in pend
 * (the other joint just switched, so the friction that holds the arm
 * jumped, or the arm's own switch left it exactly on the edge): an edge
 * slide goes on while the field inside the band pushes out and the one
 * outside pushes in, as edge_mode decides it (a field inside that neither
 * pushes out nor in counts as in: the band holds the arm). A band mode
 * exactly at |phidot| = eps leaves the band when the fields push out
 * (edge_mode from inside): its edge's root function is exactly 0 there,
 * which CVODE would ignore, and a band_push at the edge would slip on
 * inside the band with F = tau_s. 1 if the arm's mode changes. */
static int arm_edge_decides(const fu_forces *f, const double y[4],
                            fu_mode *arm, fu_mode pend)
{
    const double v = y[FU_Y_PHIDOT], eps = f->fr->phidot_eps;
    const int on_edge = is_edge(*arm);
    if (f->fr->model != FU_FRICTION_KARNOPP
        || !(on_edge || (is_band(*arm) && (v == eps || v == -eps))))
        return 0;
    fu_forces g = *f;
    g.pend = pend;
    const int side = on_edge ? (*arm == FU_MODE_EDGE_FWD ? 1 : -1)
                             : (v > 0 ? 1 : -1);
    const fu_mode next = edge_mode(&g, y, side, !on_edge);
    if (next == *arm || (is_band(next) && is_band(*arm)))
        return 0;
    *arm = next;
    return 1;
}

/* A joint at rest is exact and has velocity 0 (stuck, or about to slip). */
static int arm_at_rest(const fu_forces *f, const double y[4])
{
    return is_exact(f->fr) && y[FU_Y_PHIDOT] == 0.0;
}

static int pend_at_rest(const fu_forces *f, const double y[4])
{
    return fu_friction_pend_exact(f->frp) && y[FU_Y_THETADOT] == 0.0;
}

/* (arm, pend) is a consistent choice at y: every stuck joint's constraint
 * torque is within its level, and every joint at rest that slips
 * accelerates the way it slips (its friction opposes its motion). */
static int consistent(const fu_forces *f, const double y[4], fu_mode arm,
                      fu_mode pend, int arm_strict, int pend_strict)
{
    fu_forces g = *f;
    g.pend = pend;
    double ydot[4];
    fu_friction_rhs(&g, arm, y, ydot);
    if (arm == FU_MODE_STUCK
        && beyond(hold_friction(&g, y), breakaway_level(f->fr), arm_strict))
        return 0;
    if (pend == FU_MODE_STUCK
        && beyond(pend_stick_torque(&g, arm, y), pend_level(f), pend_strict))
        return 0;
    if (arm_at_rest(f, y) && arm != FU_MODE_STUCK
        && !(arm == FU_MODE_FORWARD ? ydot[FU_Y_PHIDOT] > 0
                                    : ydot[FU_Y_PHIDOT] < 0))
        return 0;
    if (pend_at_rest(f, y) && pend != FU_MODE_STUCK
        && !(pend == FU_MODE_FORWARD ? ydot[FU_Y_THETADOT] > 0
                                     : ydot[FU_Y_THETADOT] < 0))
        return 0;
    return 1;
}

/* Re-decides the stuck joints of (*arm, *pend) at y, the joint that had
 * the event first (pend_first), then the other: a stuck joint whose
 * constraint torque, with the other joint in its mode, is beyond its level
 * breaks away in that torque's direction; and then the other is decided
 * again (its constraint torque jumps when one joint starts or stops
 * moving). Each joint breaks away at most once, so this ends.
 *
 * Coupled through gamma, a joint that broke away with the other held may
 * then accelerate against its friction once the other slips too. So the
 * result is checked (consistent()); if it fails, the first consistent
 * choice for the joints at rest is taken, stuck joints first (fewest
 * slipping, the arm before the pendulum). The problem has one for
 * tau_s = tau_c (it is a convex minimisation); if none is found the
 * sequential decision stands. */
static void settle(const fu_forces *f, const double y[4], fu_mode *arm,
                   fu_mode *pend, int arm_strict, int pend_strict,
                   int pend_first)
{
    for (int pass = 0; pass < 3; pass++) {
        int broke = 0;
        if (pend_first)
            broke |= pend_breaks(f, y, *arm, pend, pend_strict);
        broke |= arm_breaks(f, y, arm, *pend, arm_strict);
        broke |= arm_edge_decides(f, y, arm, *pend);
        if (!pend_first)
            broke |= pend_breaks(f, y, *arm, pend, pend_strict);
        if (!broke)
            break;
    }
    if (!fu_friction_pend_exact(f->frp)
        || consistent(f, y, *arm, *pend, arm_strict, pend_strict))
        return;
    static const fu_mode choice[3] = {
        FU_MODE_STUCK, FU_MODE_FORWARD, FU_MODE_BACKWARD
    };
    const int na = arm_at_rest(f, y) ? 3 : 1;
    const int np = pend_at_rest(f, y) ? 3 : 1;
    for (int slipping = 0; slipping <= 2; slipping++) {
        for (int i = 0; i < na; i++) {
            for (int j = 0; j < np; j++) {
                const fu_mode a = na == 3 ? choice[i] : *arm;
                const fu_mode b = np == 3 ? choice[j] : *pend;
                if ((na == 3 && i > 0) + (np == 3 && j > 0) != slipping
                    || !consistent(f, y, a, b, arm_strict, pend_strict))
                    continue;
                *arm = a;
                *pend = b;
                return;
            }
        }
    }
}

/* The cause of an exact joint's change from a to b. */
static fu_cause exact_cause(fu_mode a, fu_mode b)
{
    if (a == b)
        return FU_CAUSE_NONE;
    if (b == FU_MODE_STUCK)
        return FU_CAUSE_STICK;
    if (a == FU_MODE_STUCK)
        return FU_CAUSE_BREAKAWAY;
    return FU_CAUSE_REVERSAL;
}

/* The cause of the arm's change from a to b found by settle(). */
static fu_cause arm_cause(const fu_forces *f, fu_mode a, fu_mode b)
{
    return f->fr->model == FU_FRICTION_KARNOPP ? edge_cause(a, b)
                                               : exact_cause(a, b);
}

/* The pendulum's mode by the sign of thetadot, STUCK at 0 (to be settled). */
static fu_mode pend_by_velocity(const fu_forces *f, double thetadot)
{
    if (!fu_friction_pend_exact(f->frp))
        return FU_MODE_SMOOTH;
    if (thetadot > 0)
        return FU_MODE_FORWARD;
    if (thetadot < 0)
        return FU_MODE_BACKWARD;
    return FU_MODE_STUCK;
}

fu_transition fu_friction_initial_modes(const fu_forces *f, const double y[4])
{
    fu_forces g = *f;
    g.pend = pend_by_velocity(f, y[FU_Y_THETADOT]);
    fu_transition tr = { FU_MODE_SMOOTH, g.pend, FU_CAUSE_NONE,
                         FU_CAUSE_NONE };
    tr.arm = fu_friction_initial_mode(&g, y);
    settle(f, y, &tr.arm, &tr.pend, 1, 1, 0);
    return tr;
}

fu_transition fu_friction_restart_modes(const fu_forces *f, fu_mode arm,
                                        const double y[4])
{
    fu_transition tr = { arm, f->pend, FU_CAUSE_NONE, FU_CAUSE_NONE };
    if (!fu_friction_pend_exact(f->frp)) {
        tr.arm = fu_friction_restart(f, arm, y, &tr.arm_cause);
        return tr;
    }
    fu_forces g = *f;
    g.pend = pend_by_velocity(f, y[FU_Y_THETADOT]);
    tr.pend = g.pend;
    tr.arm = fu_friction_restart(&g, arm, y, &tr.arm_cause);
    const fu_mode arm_decided = tr.arm;
    settle(f, y, &tr.arm, &tr.pend, 1, 1, 0);
    if (tr.arm != arm_decided)
        tr.arm_cause = arm_cause(f, arm, tr.arm);
    tr.pend_cause = exact_cause(f->pend, tr.pend);
    return tr;
}

/* A root of the pendulum's mode fired: thetadot reached 0 (it sticks,
 * reverses or grazes), or |F_p| reached the level (it breaks away). */
static fu_transition pend_event(const fu_forces *f, fu_mode arm, int which,
                                double y[4])
{
    fu_transition tr = { arm, f->pend, FU_CAUSE_NONE, FU_CAUSE_NONE };
    if (f->pend == FU_MODE_STUCK) {
        tr.pend = which == 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
        settle(f, y, &tr.arm, &tr.pend, 1, 1, 1);
    } else {
        y[FU_Y_THETADOT] = 0.0;
        tr.pend = FU_MODE_STUCK;
        settle(f, y, &tr.arm, &tr.pend, 1, 0, 1);
    }
    tr.pend_cause = exact_cause(f->pend, tr.pend);
    tr.arm_cause = arm_cause(f, arm, tr.arm);
    return tr;
}

fu_transition fu_friction_event(const fu_forces *f, fu_mode arm, int which,
                                double y[4])
{
    const int na = fu_friction_nroots(f->fr, arm);
    if (which >= na)
        return pend_event(f, arm, which - na, y);
    fu_transition tr = { arm, f->pend, FU_CAUSE_NONE, FU_CAUSE_NONE };
    tr.arm = fu_friction_switch(f, arm, which, y, &tr.arm_cause);
    if (f->pend != FU_MODE_STUCK && !(f->fr->model == FU_FRICTION_KARNOPP
                                      && fu_friction_pend_exact(f->frp)))
        return tr;
    /* the pendulum is held: its constraint torque (S3) jumps with the
     * arm's acceleration; the arm, if it stuck, is re-decided with it
     * (karnopp's, on a band edge, whatever the pendulum's mode) */
    const fu_mode arm_decided = tr.arm;
    settle(f, y, &tr.arm, &tr.pend, 0, 1, 0);
    if (tr.arm != arm_decided)
        tr.arm_cause = arm_cause(f, arm, tr.arm);
    tr.pend_cause = exact_cause(f->pend, tr.pend);
    return tr;
}

int fu_friction_mode_code(fu_mode m, double phidot)
{
    switch (m) {
    case FU_MODE_SMOOTH:
        return (phidot > 0) - (phidot < 0);
    case FU_MODE_FORWARD:
    case FU_MODE_EDGE_FWD:
        return 1;
    case FU_MODE_BACKWARD:
    case FU_MODE_EDGE_BWD:
        return -1;
    default:
        return 0;
    }
}

static const char *const model_names[] = {
    [FU_FRICTION_NONE] = "none",
    [FU_FRICTION_VISCOUS] = "viscous",
    [FU_FRICTION_COULOMB] = "coulomb",
    [FU_FRICTION_STICTION] = "stiction",
    [FU_FRICTION_KARNOPP] = "karnopp",
};

static const fu_names models = FU_NAMES(model_names);

const fu_names *fu_friction_model_names(void)
{
    return &models;
}

const char *fu_friction_model_name(fu_friction_model model)
{
    return fu_names_of(&models, (int)model);
}

int fu_friction_model_parse(const char *name, fu_friction_model *out)
{
    int v;
    if (fu_names_parse(&models, name, &v) != 0)
        return -1;
    *out = (fu_friction_model)v;
    return 0;
}

static const char *const cause_names[] = {
    [FU_CAUSE_NONE] = "none",
    [FU_CAUSE_STICK] = "stick",
    [FU_CAUSE_BREAKAWAY] = "breakaway",
    [FU_CAUSE_REVERSAL] = "reversal",
    [FU_CAUSE_BAND_ENTER] = "band_enter",
    [FU_CAUSE_BAND_EXIT] = "band_exit",
    [FU_CAUSE_BAND_PUSH] = "band_push",
    [FU_CAUSE_BAND_HOLD] = "band_hold",
    [FU_CAUSE_SLIDE] = "slide",
    [FU_CAUSE_SLIDE_END] = "slide_end",
};

static const fu_names causes = FU_NAMES(cause_names);

const char *fu_friction_cause_name(fu_cause c)
{
    return fu_names_of(&causes, (int)c);
}

/* the pendulum joint's (its only causes) */
static const char *const pend_cause_names[] = {
    [FU_CAUSE_NONE] = "none",
    [FU_CAUSE_STICK] = "stick_theta",
    [FU_CAUSE_BREAKAWAY] = "breakaway_theta",
    [FU_CAUSE_REVERSAL] = "reversal_theta",
};

const char *fu_friction_pend_cause_name(fu_cause c)
{
    static const fu_names pend_causes = FU_NAMES(pend_cause_names);
    return c <= FU_CAUSE_REVERSAL ? fu_names_of(&pend_causes, (int)c)
                                  : fu_names_of(&causes, (int)c);
}

static const char *const mode_names[] = {
    [FU_MODE_SMOOTH] = "smooth",
    [FU_MODE_FORWARD] = "forward",
    [FU_MODE_BACKWARD] = "backward",
    [FU_MODE_STUCK] = "stuck",
    [FU_MODE_BAND_HOLD] = "band_hold",
    [FU_MODE_BAND_PUSH_FWD] = "band_push_forward",
    [FU_MODE_BAND_PUSH_BWD] = "band_push_backward",
    [FU_MODE_EDGE_FWD] = "edge_forward",
    [FU_MODE_EDGE_BWD] = "edge_backward",
};

const char *fu_friction_mode_name(fu_mode m)
{
    static const fu_names modes = FU_NAMES(mode_names);
    return fu_names_of(&modes, (int)m);
}
