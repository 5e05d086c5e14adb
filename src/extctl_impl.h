/* The two kinds of external controller behind furuta/extctl.h: each opens
 * (errors into err, as fu_extctl_open says), updates (0 and *u, or -1 and
 * a reason in msg, without the time and label, which extctl.c adds) and
 * closes. Private to src/extctl.c, src/plugin.c and src/process.c. */
#ifndef FURUTA_EXTCTL_IMPL_H
#define FURUTA_EXTCTL_IMPL_H

#include <stddef.h>

#include "furuta/controller.h"
#include "furuta/extctl.h"

int fu_plugin_open(const fu_ext_spec *s, const fu_controller_config *cfg,
                   void **impl, fu_error *err);
int fu_plugin_update(void *impl, double t, const double *y, int n,
                     double *u, char *msg, size_t size);
void fu_plugin_close(void *impl);

int fu_process_open(const fu_ext_spec *s, double period, void **impl,
                    fu_error *err);
int fu_process_update(void *impl, double t, const double *y, int n,
                      double *u, char *msg, size_t size);
void fu_process_close(void *impl);

/* Replaces control characters in a message from outside by '?': a
 * plugin's or a child's text must not drive the terminal. */
void fu_extctl_clean(char *msg);

#endif
