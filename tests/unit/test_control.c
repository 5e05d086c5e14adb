/* Unit tests of the controller's saturation ties (furuta/control.h):
 * where u_raw sits exactly on a limit, its root function is exactly 0,
 * which CVODE ignores at the start of a segment, so the saturation must be
 * decided there by the direction u_raw moves (fu_control_tie,
 * fu_control_break_tie), as the friction modes decide theirs from the
 * forces. Checked on u = -phi with limit 0.125 (exact in binary):
 * - fu_control_tie names the limit u_raw is on, and only an exact one;
 *   never for a sampled law, nor without a limit;
 * - outwards saturates (u held at the limit, the saturated root plan),
 *   inwards desaturates, a standstill keeps the state; causes;
 * - the open-loop input against the motor's u_max, the tighter of limit
 *   and u_max;
 * - fu_control_resaturate leaves a tie unsaturated (strict), as its
 *   contract says. */
#include "check.h"
#include "furuta/control.h"

#include <string.h>

static const fu_params lund = {0.0033472, 0.003885234375, 0.002487890625,
                               0.097624828125, 0.003885234375};

static fu_control feedback_phi(void)
{
    fu_control c;
    memset(&c, 0, sizeof c);
    c.law = FU_LAW_FEEDBACK;
    c.about = FU_ABOUT_UPRIGHT;
    c.L[0] = 1.0;          /* u = -phi */
    c.limit = 0.125;
    return c;
}

static void test_tie_sides(void)
{
    const fu_control c = feedback_phi();
    fu_ctl_state st;
    const double at_lo[4] = {0.125, 1, 0, 0}, at_hi[4] = {-0.125, -1, 0, 0};
    const double inside[4] = {0.124999999, 1, 0, 0};
    const double beyond[4] = {0.125000001, 1, 0, 0};
    fu_control_init(&c, &st, &lund, at_lo, 0.0);
    CHECK(st.sat == 0);   /* strict: a tie is left to break_tie */
    CHECK(fu_control_tie(&c, &st, &lund, 0.0, at_lo) == -1);
    CHECK(fu_control_tie(&c, &st, &lund, 0.0, at_hi) == 1);
    CHECK(fu_control_tie(&c, &st, &lund, 0.0, inside) == 0);
    CHECK(fu_control_tie(&c, &st, &lund, 0.0, beyond) == 0);
    CHECK(fu_control_u_raw(&c, &st, &lund, 0.0, at_lo) == -0.125);

    fu_control unlimited = c;
    unlimited.limit = 0;
    CHECK(fu_control_tie(&unlimited, &st, &lund, 0.0, at_lo) == 0);
    fu_control sampled = c;
    sampled.period = 0.001;
    fu_ctl_state sst;
    fu_control_init(&sampled, &sst, &lund, at_lo, 0.0);
    CHECK(fu_control_tie(&sampled, &sst, &lund, 0.0, at_lo) == 0);
}

static void test_break_tie(void)
{
    const fu_control c = feedback_phi();
    fu_ctl_state st;
    const double y[4] = {0.125, 1, 0, 0};   /* u_raw = -limit, falling */
    fu_control_init(&c, &st, &lund, y, 0.0);
    const int unsat_roots = fu_control_nroots(&c, &st);

    /* moving outwards: saturated at -limit */
    CHECK(fu_control_break_tie(&c, &st, -1, -1.0) == FU_CTL_SATURATE);
    CHECK(st.sat == -1);
    CHECK(fu_control_u(&c, &st, &lund, 0.0, y) == -0.125);
    CHECK(fu_control_nroots(&c, &st) == unsat_roots - 1);
    /* the plan now watches u_raw rising back: that root is 0 here, rising */
    double g[FU_CONTROL_MAX_ROOTS];
    int dir[FU_CONTROL_MAX_ROOTS];
    fu_control_roots(&c, &st, &lund, 0.0, y, g);
    fu_control_root_dirs(&c, &st, dir);
    CHECK(g[0] == 0.0 && dir[0] == 1);
    /* again outwards: nothing changes */
    CHECK(fu_control_break_tie(&c, &st, -1, -3.0) == FU_CTL_NONE);
    CHECK(st.sat == -1);
    /* a standstill keeps the state, saturated or not */
    CHECK(fu_control_break_tie(&c, &st, -1, 0.0) == FU_CTL_NONE);
    CHECK(st.sat == -1);
    /* inwards: desaturated */
    CHECK(fu_control_break_tie(&c, &st, -1, 2.0) == FU_CTL_DESATURATE);
    CHECK(st.sat == 0);
    CHECK(fu_control_break_tie(&c, &st, -1, 0.0) == FU_CTL_NONE);
    CHECK(st.sat == 0);
    CHECK(fu_control_break_tie(&c, &st, -1, 2.0) == FU_CTL_NONE);
    CHECK(st.sat == 0);
    /* the high side, mirrored */
    CHECK(fu_control_break_tie(&c, &st, 1, 1e-12) == FU_CTL_SATURATE);
    CHECK(st.sat == 1);
    CHECK(fu_control_break_tie(&c, &st, 1, -1e-12) == FU_CTL_DESATURATE);
    CHECK(st.sat == 0);
}

static void test_open_loop_u_max(void)
{
    fu_control c;
    memset(&c, 0, sizeof c);
    c.law = FU_LAW_OPEN;
    c.R_m = 1;
    c.k_t = 1;
    c.u_max = 0.25;
    c.limit = 0.125;   /* the tighter one counts */
    fu_ctl_state st;
    const double y[4] = {0, 0, 0, 0};
    fu_control_init(&c, &st, &lund, y, 0.0);
    CHECK(fu_control_tie(&c, &st, &lund, 0.125, y) == 1);
    CHECK(fu_control_tie(&c, &st, &lund, 0.25, y) == 0);
    fu_control_resaturate(&c, &st, &lund, 0.125, y);
    CHECK(st.sat == 0);
    fu_control_resaturate(&c, &st, &lund, 0.25, y);
    CHECK(st.sat == 1);
    CHECK(fu_control_u(&c, &st, &lund, 0.25, y) == 0.125);
}

int main(void)
{
    test_tie_sides();
    test_break_tie();
    test_open_loop_u_max();
    return check_done();
}
