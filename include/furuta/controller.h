/* The controller plugin interface: what a shared object implements to be
 * the controller of a scenario with `[input] type = plugin`
 * (furuta-sim-scenario(5), "[input] plugin").
 *
 * A plugin needs only this header: it calls nothing of libfuruta and is
 * built on its own, e.g.
 *
 *     cc -shared -fPIC -o my_ctl.so my_ctl.c
 *
 * It exports one function, named FU_CONTROLLER_ENTRY_NAME, that returns a
 * pointer to a static fu_controller whose abi_version is the
 * FU_CONTROLLER_ABI_VERSION it was compiled with. furuta-sim loads the
 * object (dlopen), reads abi_version first and refuses a plugin built for
 * another version of this interface with a message naming both versions,
 * before it touches any other member. Then, for each run:
 *
 *   create   once, before t = 0, with the scenario's [controller] keys as
 *            strings (the plugin parses them; unknown or bad keys are its
 *            errors to report);
 *   update   sampled (period > 0): once at every sampling instant
 *            t = k * period (k = 0, 1, ...; t computed as the double
 *            product k * period, as the built-in sampled feedback law),
 *            with the measured state there; u is held (zero-order hold)
 *            until the next instant. Calls come in increasing t, exactly
 *            once per instant: the controller may keep state (filters,
 *            integrators, a counter).
 *            continuous (period = 0): wherever the integrator evaluates
 *            the right-hand side or its root functions, at trial states
 *            that need not lie on the final trajectory and at times that
 *            may repeat or go back: u must be a pure, smooth function of
 *            (t, state), with no state of its own. A kink or jump inside
 *            it is not located as an event (the built-in continuous law's
 *            saturation corners are); the solver's error control steps
 *            through it, at smaller steps and lower accuracy.
 *   destroy  once, after the last update (also after a failed run, but
 *            not when create failed).
 *
 * u is the actuator signal: a torque [N m], or a voltage [V] when the
 * scenario has a [motor]; [input] limit and the motor's u_max, when given,
 * saturate it after update.
 *
 * Errors: create and update return 0 on success; non-zero means failure,
 * with a NUL-terminated message written into msg (msg_size bytes, at
 * least 256). A failed create stops before the run (exit status 2, bad
 * input); a failed update, or a u that is NaN or infinite, stops the run
 * there (exit status 3, the rows up to then kept, as for a solver
 * failure). The functions are called from one thread at a time; one
 * process may hold several instances (each create returns its own).
 *
 * The measured state is an array of n numbers (n = FU_CONTROLLER_NSTATE in
 * this version): phi [rad], phidot [rad/s], theta [rad] (0 upright, not
 * wrapped), thetadot [rad/s], as the built-in sampled law sees them. */
#ifndef FURUTA_CONTROLLER_H
#define FURUTA_CONTROLLER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version of this interface: changes whenever fu_controller or
 * fu_controller_config change layout or meaning. */
#define FU_CONTROLLER_ABI_VERSION 1

/* The name of the function a plugin exports. */
#define FU_CONTROLLER_ENTRY_NAME "furuta_controller"

/* The measured state's length, and its order. */
#define FU_CONTROLLER_NSTATE 4
enum { FU_CONTROLLER_PHI, FU_CONTROLLER_PHIDOT, FU_CONTROLLER_THETA,
       FU_CONTROLLER_THETADOT };

/* What create is told. Valid only during the call: copy what is kept. */
typedef struct fu_controller_config {
    int abi_version;           /* FU_CONTROLLER_ABI_VERSION of the host */
    double period;             /* [s]: > 0 sampled, 0 continuous */
    int nstate;                /* the measured state's length n */
    int motor;                 /* 1: u is a voltage, 0: a torque */
    int nkeys;                 /* the [controller] section, in file order */
    const char *const *keys;   /* (--set overrides in place) */
    const char *const *values;
    const char *scenario;      /* the scenario's name, for messages */
} fu_controller_config;

typedef struct fu_controller {
    /* first, so that any version can read it: FU_CONTROLLER_ABI_VERSION */
    int abi_version;
    const char *name;          /* for messages; may be NULL */
    /* *self gets the instance (may stay NULL if the plugin needs none) */
    int (*create)(const fu_controller_config *cfg, void **self, char *msg,
                  size_t msg_size);
    /* *u gets the actuator signal at time t for the measured state
     * measured[0..n-1] */
    int (*update)(void *self, double t, const double *measured, int n,
                  double *u, char *msg, size_t msg_size);
    void (*destroy)(void *self);   /* may be NULL */
} fu_controller;

/* The entry point's type: a plugin defines
 *     const fu_controller *furuta_controller(void) { return &my_ctl; }
 * (with default visibility; return NULL to refuse to load). */
typedef const fu_controller *(*fu_controller_entry)(void);

#ifdef __cplusplus
}
#endif

#endif
