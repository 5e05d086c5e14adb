/* Simulated encoder measurements, for the rows and the loop (see
 * furuta/measure.h). */
#include "furuta/measure.h"

#include <math.h>
#include <string.h>

#include "furuta/model.h"
#include "names.h"

static const double two_pi = 6.28318530717958647692;

int fu_measure_active(const fu_measure *m)
{
    return m->encoder_counts > 0 || m->noise_std > 0.0;
}

/* splitmix64 (Steele, Lea and Flood, 2014): turns one 64-bit seed into
 * well-mixed words, the seeding its authors recommend for xoshiro. */
static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

void fu_measure_init(fu_measure_state *st, const fu_measure *m)
{
    uint64_t x = (uint64_t)m->seed;
    for (int i = 0; i < 4; i++)
        st->s[i] = splitmix64(&x);
    /* splitmix64 is a bijection of its counter: four consecutive outputs
     * are never all zero, so the xoshiro state is valid */
    st->step = m->encoder_counts > 0 ? two_pi / (double)m->encoder_counts
                                     : 0.0;
    st->noise_std = m->noise_std;
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

uint64_t fu_measure_next(fu_measure_state *st)
{
    uint64_t *s = st->s;
    const uint64_t result = rotl(s[1] * 5, 7) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double fu_measure_uniform(fu_measure_state *st)
{
    return (double)(fu_measure_next(st) >> 11) * 0x1.0p-53;
}

void fu_measure_gauss_pair(fu_measure_state *st, double *z1, double *z2)
{
    double u, v, s;
    do {
        u = 2.0 * fu_measure_uniform(st) - 1.0;
        v = 2.0 * fu_measure_uniform(st) - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = sqrt(-2.0 * log(s) / s);
    *z1 = u * f;
    *z2 = v * f;
}

double fu_measure_quantise(double x, double step)
{
    return nearbyint(x / step) * step;
}

void fu_measure_apply(fu_measure_state *st, double *phi, double *theta)
{
    if (st->noise_std > 0.0) {
        double z1, z2;
        fu_measure_gauss_pair(st, &z1, &z2);
        *phi += st->noise_std * z1;
        *theta += st->noise_std * z2;
    }
    if (st->step > 0.0) {
        *phi = fu_measure_quantise(*phi, st->step);
        *theta = fu_measure_quantise(*theta, st->step);
    }
}

/* ---- the loop's sensor ------------------------------------------------ */

int fu_sensor_active(const fu_sensor *s)
{
    return fu_measure_active(&s->enc) || s->velocity != FU_VEL_EXACT;
}

void fu_sensor_init(fu_sensor_state *st, const fu_sensor *s, double period)
{
    memset(st, 0, sizeof *st);
    fu_measure_init(&st->enc, &s->enc);
    st->velocity = s->velocity;
    st->period = period;
    const double wT = s->cutoff * period;
    switch (s->velocity) {
    case FU_VEL_EXACT:
    case FU_VEL_DIFFERENCE:
        break;
    case FU_VEL_TUSTIN:
        st->a = (2.0 - wT) / (2.0 + wT);
        st->b = 2.0 * s->cutoff / (2.0 + wT);
        break;
    case FU_VEL_BACKWARD_EULER:
        st->a = 1.0 / (1.0 + wT);
        st->b = s->cutoff / (1.0 + wT);
        break;
    }
}

/* The velocity estimate of one joint from its new measured angle q. */
static double estimate(fu_sensor_state *st, int joint, double q)
{
    const double dq = st->reads > 0 ? q - st->q[joint] : 0.0;
    double v;
    if (st->velocity == FU_VEL_DIFFERENCE)
        v = dq / st->period;
    else
        v = st->a * st->v[joint] + st->b * dq;
    st->q[joint] = q;
    st->v[joint] = v;
    return v;
}

void fu_sensor_read(fu_sensor_state *st, const double y[4], double m[4])
{
    memcpy(m, y, 4 * sizeof *m);
    fu_measure_apply(&st->enc, &m[FU_Y_PHI], &m[FU_Y_THETA]);
    if (st->velocity != FU_VEL_EXACT) {
        m[FU_Y_PHIDOT] = estimate(st, 0, m[FU_Y_PHI]);
        m[FU_Y_THETADOT] = estimate(st, 1, m[FU_Y_THETA]);
    }
    st->reads++;
}

static const char *const velocity_names[] = {
    [FU_VEL_EXACT] = "exact",
    [FU_VEL_DIFFERENCE] = "difference",
    [FU_VEL_TUSTIN] = "tustin",
    [FU_VEL_BACKWARD_EULER] = "backward_euler",
};

static const fu_names velocities = FU_NAMES(velocity_names);

const fu_names *fu_measure_velocity_names(void)
{
    return &velocities;
}

const char *fu_measure_velocity_name(fu_velocity v)
{
    return fu_names_of(&velocities, (int)v);
}

int fu_measure_velocity_parse(const char *name, fu_velocity *out)
{
    int v;
    if (fu_names_parse(&velocities, name, &v) != 0)
        return -1;
    *out = (fu_velocity)v;
    return 0;
}
