/* A controller plugin that fails on request, for tests/ctl/run.sh. Its
 * [controller] keys: mode = ok | create | error | nan | inf (what to do),
 * at = T (update misbehaves from t >= T on; default 0). It returns u = 0
 * while it behaves. Compiled three more ways (tests/ctl/meson.build):
 * -DBAD_VERSION (reports interface version 999), -DNO_ENTRY (exports no
 * entry point), -DNULL_ENTRY (its entry point returns NULL). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/controller.h"

typedef struct bad {
    char mode[16];
    double at;
} bad;

static int create(const fu_controller_config *cfg, void **self, char *msg,
                  size_t size)
{
    bad *b = calloc(1, sizeof *b);
    if (b == NULL)
        return -1;
    strcpy(b->mode, "ok");
    for (int i = 0; i < cfg->nkeys; i++) {
        if (strcmp(cfg->keys[i], "mode") == 0)
            snprintf(b->mode, sizeof b->mode, "%s", cfg->values[i]);
        else if (strcmp(cfg->keys[i], "at") == 0)
            b->at = strtod(cfg->values[i], NULL);
    }
    if (strcmp(b->mode, "create") == 0) {
        snprintf(msg, size, "[controller] mode = create: refusing\x1b[2J "
                 "as asked (period %g, %d keys)", cfg->period, cfg->nkeys);
        free(b);
        return -1;
    }
    *self = b;
    return 0;
}

static int update(void *self, double t, const double *y, int n, double *u,
                  char *msg, size_t size)
{
    (void)y;
    (void)n;
    const bad *b = self;
    *u = 0.0;
    if (t < b->at)
        return 0;
    if (strcmp(b->mode, "error") == 0) {
        snprintf(msg, size, "the sensor is unplugged");
        return 1;
    }
    if (strcmp(b->mode, "nan") == 0)
        *u = NAN;
    else if (strcmp(b->mode, "inf") == 0)
        *u = -INFINITY;
    return 0;
}

static void destroy(void *self)
{
    free(self);
}

#ifdef BAD_VERSION
#define VERSION 999
#else
#define VERSION FU_CONTROLLER_ABI_VERSION
#endif

static const fu_controller bad_controller = {
    VERSION, "bad_plugin", create, update, destroy,
};

#ifndef NO_ENTRY
const fu_controller *furuta_controller(void);

const fu_controller *furuta_controller(void)
{
#ifdef NULL_ENTRY
    return (void)bad_controller, NULL;
#else
    return &bad_controller;
#endif
}
#else
/* something else exported, so that the object is a valid plugin file */
const fu_controller *not_the_entry(void);

const fu_controller *not_the_entry(void)
{
    return &bad_controller;
}
#endif
