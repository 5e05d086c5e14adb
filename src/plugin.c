/* Controller plugins (furuta/controller.h): a shared object loaded with
 * libc's dlopen, checked for its entry point and interface version before
 * anything else of it is used. */
#include "extctl_impl.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct plugin {
    void *dl;
    const fu_controller *api;
    void *self;
} plugin;

/* msg from the plugin: terminated, and without control characters */
static const char *plugin_text(char *msg, size_t size)
{
    msg[size - 1] = '\0';
    fu_extctl_clean(msg);
    return msg[0] ? msg : "(no message)";
}

/* The entry point of pl->dl, or NULL with err set. */
static const fu_controller *entry_api(const fu_ext_spec *s, plugin *pl,
                                      fu_error *err)
{
    void *sym = dlsym(pl->dl, FU_CONTROLLER_ENTRY_NAME);
    if (sym == NULL) {
        fu_error_set(err, "%s: %s: no function %s() in it (a controller "
                     "plugin defines it: furuta/controller.h)", s->where,
                     s->label, FU_CONTROLLER_ENTRY_NAME);
        return NULL;
    }
    /* POSIX: dlsym's object pointer holds the function's address */
    fu_controller_entry entry;
    memcpy(&entry, &sym, sizeof entry);
    const fu_controller *api = entry();
    if (api == NULL) {
        fu_error_set(err, "%s: %s: %s() returned NULL (the plugin refuses "
                     "to load)", s->where, s->label,
                     FU_CONTROLLER_ENTRY_NAME);
        return NULL;
    }
    if (api->abi_version != FU_CONTROLLER_ABI_VERSION) {
        fu_error_set(err, "%s: %s: built for controller interface version "
                     "%d, this furuta-sim has version %d (rebuild the "
                     "plugin with this furuta/controller.h)", s->where,
                     s->label, api->abi_version, FU_CONTROLLER_ABI_VERSION);
        return NULL;
    }
    if (api->create == NULL || api->update == NULL) {
        fu_error_set(err, "%s: %s: its fu_controller has no %s function",
                     s->where, s->label,
                     api->create == NULL ? "create" : "update");
        return NULL;
    }
    return api;
}

int fu_plugin_open(const fu_ext_spec *s, const fu_controller_config *cfg,
                   void **impl, fu_error *err)
{
    *impl = NULL;
    plugin *pl = calloc(1, sizeof *pl);
    if (pl == NULL)
        return fu_error_code_set(err, FU_ERR_NOMEM, "%s: %s: out of memory",
                                 s->where, s->label);
    dlerror();
    pl->dl = dlopen(s->plugin, RTLD_NOW | RTLD_LOCAL);
    if (pl->dl == NULL) {
        const char *why = dlerror();
        char text[1024];
        snprintf(text, sizeof text, "%s", why ? why : "unknown error");
        fu_extctl_clean(text);
        fu_error_set(err, "%s: %s: cannot load: %s", s->where, s->label,
                     text);
        goto fail;
    }
    pl->api = entry_api(s, pl, err);
    if (pl->api == NULL)
        goto fail;
    char msg[1024] = "";
    if (pl->api->create(cfg, &pl->self, msg, sizeof msg) != 0) {
        fu_error_set(err, "%s: %s: create failed: %s", s->where, s->label,
                     plugin_text(msg, sizeof msg));
        goto fail;
    }
    *impl = pl;
    return 0;

fail:
    if (pl->dl)
        dlclose(pl->dl);
    free(pl);
    return -1;
}

int fu_plugin_update(void *impl, double t, const double *y, int n,
                     double *u, char *msg, size_t size)
{
    plugin *pl = impl;
    char text[1024];
    text[0] = '\0';
    if (pl->api->update(pl->self, t, y, n, u, text, sizeof text) == 0)
        return 0;
    snprintf(msg, size, "update failed: %s", plugin_text(text, sizeof text));
    return -1;
}

void fu_plugin_close(void *impl)
{
    plugin *pl = impl;
    if (pl == NULL)
        return;
    if (pl->api->destroy)
        pl->api->destroy(pl->self);
    dlclose(pl->dl);
    free(pl);
}
