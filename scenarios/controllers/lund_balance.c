/* A controller plugin (furuta/controller.h): the balancing law of
 * furuta-sim's sampled feedback, u = -L (x - x0) saturated at +-limit,
 * written the way the built-in law computes it (src/control.c), so that
 * lund-balance-plugin.ini gives the trajectory of lund-balance-sampled.ini.
 *
 * [controller] keys: gains = l_phi, l_phidot, l_theta, l_thetadot
 * (required), limit (>= 0, default 0: none), about = upright | hanging
 * (default upright).
 *
 * Build (furuta-sim's test build does it too):
 *     cc -std=c11 -shared -fPIC -I/usr/local/include -o lund_balance.so \
 *         lund_balance.c -lm
 * (or `pkg-config --cflags furuta` for the include path). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <furuta/controller.h>

#define PI 3.14159265358979323846

typedef struct balance {
    double L[4];
    double limit;
    double theta0;   /* 0 upright, pi hanging */
} balance;

/* The whole of s as a finite number (blanks around it allowed). */
static int parse_number(const char *s, double *out)
{
    char *end;
    errno = 0;
    const double x = strtod(s, &end);
    if (end == s || errno != 0 || !isfinite(x))
        return -1;
    while (*end == ' ' || *end == '\t')
        end++;
    *out = x;
    return *end == '\0' || *end == ',' ? (int)(end - s) : -1;
}

static int parse_gains(const char *s, double L[4])
{
    for (int i = 0; i < 4; i++) {
        const int n = parse_number(s, &L[i]);
        if (n < 0 || (s[n] == ',') != (i < 3))
            return -1;
        s += n + (i < 3);
    }
    return 0;
}

static int create(const fu_controller_config *cfg, void **self, char *msg,
                  size_t size)
{
    balance b = { { 0 }, 0.0, 0.0 };
    int have_gains = 0;
    for (int i = 0; i < cfg->nkeys; i++) {
        const char *k = cfg->keys[i], *v = cfg->values[i];
        if (strcmp(k, "gains") == 0) {
            if (parse_gains(v, b.L) != 0) {
                snprintf(msg, size, "[controller] gains = %s: expected four "
                         "numbers l_phi, l_phidot, l_theta, l_thetadot", v);
                return -1;
            }
            have_gains = 1;
        } else if (strcmp(k, "limit") == 0) {
            if (parse_number(v, &b.limit) < 0 || v[strlen(v) - 1] == ','
                || !(b.limit >= 0)) {
                snprintf(msg, size, "[controller] limit = %s: expected a "
                         "number >= 0", v);
                return -1;
            }
        } else if (strcmp(k, "about") == 0) {
            if (strcmp(v, "upright") != 0 && strcmp(v, "hanging") != 0) {
                snprintf(msg, size, "[controller] about = %s: expected "
                         "upright or hanging", v);
                return -1;
            }
            b.theta0 = strcmp(v, "hanging") == 0 ? PI : 0.0;
        } else {
            snprintf(msg, size, "[controller] unknown key %s (known: gains, "
                     "limit, about)", k);
            return -1;
        }
    }
    if (!have_gains) {
        snprintf(msg, size, "[controller] gains is required");
        return -1;
    }
    balance *p = malloc(sizeof *p);
    if (p == NULL) {
        snprintf(msg, size, "out of memory");
        return -1;
    }
    *p = b;
    *self = p;
    return 0;
}

static int update(void *self, double t, const double *x, int n, double *u,
                  char *msg, size_t size)
{
    (void)t;
    const balance *b = self;
    if (n < 4) {
        snprintf(msg, size, "expected 4 measured states, got %d", n);
        return -1;
    }
    /* the theta error wrapped to (-pi, pi], as control.c's nearest_wrap */
    const double th = x[FU_CONTROLLER_THETA];
    const long wrap = (long)ceil((th - b->theta0 - PI) / (2.0 * PI));
    const double err = th - b->theta0 - 2.0 * PI * (double)wrap;
    double v = -(b->L[0] * x[FU_CONTROLLER_PHI]
                 + b->L[1] * x[FU_CONTROLLER_PHIDOT] + b->L[2] * err
                 + b->L[3] * x[FU_CONTROLLER_THETADOT]);
    if (b->limit > 0)
        v = fmax(-b->limit, fmin(v, b->limit));
    *u = v;
    return 0;
}

static void destroy(void *self)
{
    free(self);
}

static const fu_controller balance_controller = {
    FU_CONTROLLER_ABI_VERSION, "lund_balance", create, update, destroy,
};

const fu_controller *furuta_controller(void);

const fu_controller *furuta_controller(void)
{
    return &balance_controller;
}
