/* Simulated measurements: what a real rig's encoders would report instead of
 * the exact angles, and what a sampled controller reads. The integration
 * stays exact: measurements change only what is written ([output]
 * encoder_counts, noise_std, seed: the rows) and what a sampled law holds
 * ([sensor]: fu_sensor_read below). Both use one definition of an encoder
 * reading, fu_measure_apply.
 *
 * For each reading (a row, or a sample of the loop), in this order: independent Gaussian noise of standard
 * deviation noise_std is added to phi and to theta (the noise acts on the
 * angle the encoder sees, e.g. vibration or a wobbling disc), then both are
 * quantised to the encoder's step q = 2 pi / encoder_counts by rounding to
 * the nearest multiple (an incremental encoder counts whole steps; rounding
 * rather than truncating models one whose zero is calibrated to the middle
 * of a step, so the quantisation error is in [-q/2, q/2] with mean 0). So a
 * quantised column always holds whole multiples of q. Other columns
 * (velocities, torques) stay exact; energy and p_phi are computed from the
 * row as written, i.e. from the measured theta.
 *
 * The noise is deterministic for a given seed: xoshiro256** (Blackman and
 * Vigna, 2018) seeded through splitmix64, and Gaussian pairs by Marsaglia's
 * polar method, one pair (phi, theta) per row. No rand(): its sequence
 * differs between C libraries. */
#ifndef FURUTA_MEASURE_H
#define FURUTA_MEASURE_H

#include <stdint.h>

/* The keys encoder_counts, noise_std, seed ([output] for the rows, [sensor]
 * for the loop). */
typedef struct fu_measure {
    long encoder_counts;   /* counts per revolution; 0: not quantised */
    double noise_std;      /* [rad]; 0: no noise */
    long seed;             /* >= 0 */
} fu_measure;

/* The random stream and the settings of one run. */
typedef struct fu_measure_state {
    uint64_t s[4];         /* xoshiro256** state, never all zero */
    double step;           /* 2 pi / encoder_counts, or 0 */
    double noise_std;
} fu_measure_state;

/* 1 when m changes anything (noise or quantisation), else 0. */
int fu_measure_active(const fu_measure *m);

/* Seeds the stream from m->seed and takes over the settings. */
void fu_measure_init(fu_measure_state *st, const fu_measure *m);

/* The next 64 random bits of xoshiro256**. */
uint64_t fu_measure_next(fu_measure_state *st);

/* A uniform double in [0, 1) with 53 random bits. */
double fu_measure_uniform(fu_measure_state *st);

/* Two independent standard normal deviates (Marsaglia's polar method). */
void fu_measure_gauss_pair(fu_measure_state *st, double *z1, double *z2);

/* x rounded to the nearest multiple of step (step > 0): k * step with k an
 * integer. */
double fu_measure_quantise(double x, double step);

/* One row: noise on *phi and *theta, then quantisation, as described above.
 * Draws one Gaussian pair when noise_std > 0 (so the stream depends on the
 * number of rows only). */
void fu_measure_apply(fu_measure_state *st, double *phi, double *theta);

/* ---- the loop's sensor ([sensor]) ----------------------------------------
 *
 * What a sampled controller reads at its sampling instants t_k = k T: the
 * angles through the encoders (fu_measure_apply: noise, then quantisation),
 * and the velocities either exact or estimated from the measured angles q_k
 * as a rig's software does, each joint on its own:
 *
 *   difference       v_k = (q_k - q_{k-1}) / T
 *   tustin           the filter w s / (s + w) discretised by Tustin's rule
 *                    s = (2/T)(1 - z^-1)/(1 + z^-1):
 *                    v_k = a v_{k-1} + b (q_k - q_{k-1}),
 *                    a = (2 - w T)/(2 + w T), b = 2 w/(2 + w T)
 *   backward_euler   the same filter by s = (1 - z^-1)/T:
 *                    a = 1/(1 + w T), b = w/(1 + w T)
 *
 * with w the cutoff (50 rad/s: the common 50 s/(s + 50)). Before the first
 * sample there is no earlier count: q_{-1} = q_0 and v_{-1} = 0, so every
 * estimator reads v_0 = 0. */

typedef enum fu_velocity {
    FU_VEL_EXACT,            /* the exact phidot, thetadot */
    FU_VEL_DIFFERENCE,
    FU_VEL_TUSTIN,
    FU_VEL_BACKWARD_EULER
} fu_velocity;

/* The [sensor] keys. */
typedef struct fu_sensor {
    fu_measure enc;          /* encoder_counts, noise_std, seed */
    fu_velocity velocity;
    double cutoff;           /* w [rad/s] of the two filters */
} fu_sensor;

/* The sensor of one run: its random stream and its memory. */
typedef struct fu_sensor_state {
    fu_measure_state enc;
    fu_velocity velocity;
    double period;
    double a, b;             /* the filters' coefficients (above) */
    double q[2];             /* the last measured phi, theta */
    double v[2];             /* the last velocity estimates */
    long reads;              /* samples read so far */
} fu_sensor_state;

/* 1 when the sensor changes anything (encoders or estimated velocities),
 * else 0: then fu_sensor_read copies the state. */
int fu_sensor_active(const fu_sensor *s);

/* Seeds the stream and takes over the settings, for samples period apart
 * (period > 0 unless the sensor is inactive). */
void fu_sensor_init(fu_sensor_state *st, const fu_sensor *s, double period);

/* The measured state m (phi, phidot, theta, thetadot as the controller
 * reads them) at the next sampling instant, from the exact state y there.
 * Call it once per sampling instant, in order; m may not alias y. */
void fu_sensor_read(fu_sensor_state *st, const double y[4], double m[4]);

/* "exact", "difference", "tustin", "backward_euler"; and back (-1 for an
 * unknown name). */
const char *fu_measure_velocity_name(fu_velocity v);
int fu_measure_velocity_parse(const char *name, fu_velocity *out);

#endif
