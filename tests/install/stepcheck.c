/* A control loop outside the build, compiled by tests/install/library.sh
 * against the INSTALLED libfuruta with pkg-config's flags: the step API
 * (furuta/session.h) as a caller uses it.
 *
 *   stepcheck SCENARIO H U0 U1 ... [-- SET...]
 *       opens a session on SCENARIO (with the --set-style overrides SET),
 *       resets it to the scenario's initial state, holds U0 over [0, H),
 *       U1 over [H, 2 H), ..., each step of length (k + 1) H - k H so that
 *       the times reached are the doubles k H; prints, after the reset and
 *       after each step, "t phi phidot theta thetadot" (%.17g, which reads
 *       back as the same doubles), then "events N", the friction events of
 *       all steps
 * Any failure: the error's message on stderr, fu_error_exit_status. */
#include <furuta/furuta.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void print_state(const fu_session *s)
{
    fu_session_view v;
    fu_session_read(s, &v);
    printf("%.17g %.17g %.17g %.17g %.17g\n", v.t, v.y[0], v.y[1], v.y[2],
           v.y[3]);
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: stepcheck SCENARIO H U0 U1 ... [-- SET...]\n");
        return 1;
    }
    int nu = 0;
    while (3 + nu < argc && strcmp(argv[3 + nu], "--") != 0)
        nu++;
    const int first_set = 3 + nu + 1;
    const int nsets = first_set < argc ? argc - first_set : 0;
    const char *const *sets = (const char *const *)argv + first_set;
    char *end;
    const double h = strtod(argv[2], &end);
    if (*end != '\0' || !(h > 0)) {
        fprintf(stderr, "stepcheck: bad step '%s'\n", argv[2]);
        return 1;
    }

    fu_error err;
    fu_error_clear(&err);
    fu_session *s = fu_session_load(argv[1], sets, nsets, &err);
    if (s == NULL || fu_session_reset(s, NULL, 0, &err) != 0) {
        fprintf(stderr, "%s\n", err.msg);
        fu_session_close(s);
        return fu_error_exit_status(&err);
    }
    print_state(s);
    size_t events = 0;
    for (int k = 0; k < nu; k++) {
        const double u = strtod(argv[3 + k], &end);
        if (*end != '\0') {
            fprintf(stderr, "stepcheck: bad input '%s'\n", argv[3 + k]);
            fu_session_close(s);
            return 1;
        }
        if (fu_session_step(s, u, (k + 1) * h - k * h, &err) != 0) {
            fprintf(stderr, "%s\n", err.msg);
            fu_session_close(s);
            return fu_error_exit_status(&err);
        }
        size_t n;
        fu_session_events(s, &n);
        events += n;
        print_state(s);
    }
    printf("events %zu\n", events);
    fu_session_close(s);
    return 0;
}
