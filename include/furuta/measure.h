/* Simulated measurements: what a real rig's encoders would report instead of
 * the exact angles. Applied to the output rows only; the integration stays
 * exact.
 *
 * For each row, in this order: independent Gaussian noise of standard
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

/* The [output] keys encoder_counts, noise_std, seed. */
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

#endif
