/* Controllers in a child process: `[input] command` run by /bin/sh -c in
 * its own process group, with pipes on its standard input and output. The
 * line protocol (furuta-sim-scenario(5), "Controllers in a process"): for
 * each sampling instant one line "t phi phidot theta thetadot" to the
 * child, one line holding one number, u, back; the [controller] keys and
 * the period in its environment. Every wait is bounded by the timeout; a
 * child that fails is killed (its whole process group) and reaped before
 * the error is reported. A write to a child that is gone fails with EPIPE
 * instead of raising SIGPIPE, which is blocked for the write. */
#include "extctl_impl.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "furuta/ini.h"

extern char **environ;

#define LINE_MAX_BYTES 4096

typedef struct process {
    pid_t pid;            /* 0 once reaped */
    int status;           /* waitpid's, once reaped */
    int to, from;         /* our ends of the pipes; -1 when closed */
    double timeout;
    char buf[LINE_MAX_BYTES];   /* read ahead, not yet a whole line */
    size_t len;
} process;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void sleep_seconds(double s)
{
    struct timespec ts = { (time_t)s, (long)((s - floor(s)) * 1e9) };
    nanosleep(&ts, NULL);
}

/* poll's timeout for a deadline: at least 0, rounded up. */
static int poll_ms(double deadline)
{
    const double ms = ceil((deadline - now()) * 1e3);
    return ms <= 0 ? 0 : ms > 1e9 ? 1000000000 : (int)ms;
}

static void close_fd(int *fd)
{
    if (*fd >= 0)
        close(*fd);
    *fd = -1;
}

/* ---- the child's end -------------------------------------------------- */

static int is_ours(const char *entry)
{
    return strncmp(entry, "FURUTA_CONTROLLER_", 18) == 0
           || strncmp(entry, "FURUTA_PROTOCOL=", 16) == 0
           || strncmp(entry, "FURUTA_PERIOD=", 14) == 0;
}

/* The child's environment: ours less the protocol's names, then
 * FURUTA_PROTOCOL, FURUTA_PERIOD and FURUTA_CONTROLLER_<key> for every
 * [controller] key. env[0..*borrowed-1] are our environment's strings,
 * the rest allocated (free_env). NULL when out of memory. */
static char **child_env(const fu_ext_spec *s, double period,
                        size_t *borrowed)
{
    size_t n = 0;
    while (environ && environ[n])
        n++;
    char **env = calloc(n + (size_t)s->nkeys + 3, sizeof *env);
    if (env == NULL)
        return NULL;
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (!is_ours(environ[i]))
            env[k++] = environ[i];
    *borrowed = k;
    const size_t size = 64;
    if ((env[k++] = malloc(size)) == NULL
        || (env[k++] = malloc(size)) == NULL)
        goto nomem;
    snprintf(env[k - 2], size, "FURUTA_PROTOCOL=1");
    snprintf(env[k - 1], size, "FURUTA_PERIOD=%.17g", period);
    for (int i = 0; i < s->nkeys; i++) {
        const size_t len = strlen("FURUTA_CONTROLLER_=") + strlen(s->keys[i])
                           + strlen(s->values[i]) + 1;
        if ((env[k++] = malloc(len)) == NULL)
            goto nomem;
        snprintf(env[k - 1], len, "FURUTA_CONTROLLER_%s=%s", s->keys[i],
                 s->values[i]);
    }
    return env;

nomem:
    for (size_t i = *borrowed; i < k; i++)
        free(env[i]);
    free(env);
    return NULL;
}

static void free_env(char **env, size_t borrowed)
{
    if (env == NULL)
        return;
    for (size_t i = borrowed; env[i]; i++)
        free(env[i]);
    free(env);
}

/* The exec'd child: its pipes as 0 and 1 (through descriptors above 2, in
 * case a pipe got 0 or 1 itself), its own process group, its directory.
 * Only async-signal-safe calls after fork. */
static void run_child(const fu_ext_spec *s, int in, int out, char **env)
{
    setpgid(0, 0);
    const int a = fcntl(in, F_DUPFD_CLOEXEC, 3);
    const int b = fcntl(out, F_DUPFD_CLOEXEC, 3);
    if (a < 0 || b < 0 || dup2(a, 0) < 0 || dup2(b, 1) < 0)
        _exit(126);
    if (chdir(s->directory) != 0) {
        static const char m[] = "furuta-sim: [input] directory: cannot "
                                "change to it\n";
        (void)!write(2, m, sizeof m - 1);
        _exit(126);
    }
    char *argv[] = { "sh", "-c", s->command, NULL };
    execve("/bin/sh", argv, env);
    _exit(127);
}

static int cloexec_pipe(int fd[2])
{
    if (pipe(fd) != 0)
        return -1;
    fcntl(fd[0], F_SETFD, FD_CLOEXEC);
    fcntl(fd[1], F_SETFD, FD_CLOEXEC);
    return 0;
}

int fu_process_open(const fu_ext_spec *s, double period, void **impl,
                    fu_error *err)
{
    *impl = NULL;
    int in[2] = { -1, -1 }, out[2] = { -1, -1 };
    size_t kept = 0;
    char **env = child_env(s, period, &kept);
    process *p = calloc(1, sizeof *p);
    if (p == NULL || env == NULL) {
        free(p);
        free_env(env, kept);
        return fu_error_code_set(err, FU_ERR_NOMEM, "%s: %s: out of memory",
                                 s->where, s->label);
    }
    p->to = p->from = -1;
    p->timeout = s->timeout;
    if (cloexec_pipe(in) != 0 || cloexec_pipe(out) != 0) {
        fu_error_code_set(err, FU_ERR_NOMEM, "%s: %s: cannot make a pipe: "
                          "%s", s->where, s->label, strerror(errno));
        goto fail;
    }
    p->pid = fork();
    if (p->pid < 0) {
        fu_error_code_set(err, FU_ERR_NOMEM, "%s: %s: cannot start it: "
                          "fork: %s", s->where, s->label, strerror(errno));
        goto fail;
    }
    if (p->pid == 0)
        run_child(s, in[0], out[1], env);
    setpgid(p->pid, p->pid);   /* also here: no race with a kill */
    close_fd(&in[0]);
    close_fd(&out[1]);
    p->to = in[1];
    p->from = out[0];
    fcntl(p->to, F_SETFL, fcntl(p->to, F_GETFL) | O_NONBLOCK);
    free_env(env, kept);
    *impl = p;
    return 0;

fail:
    close_fd(&in[0]);
    close_fd(&in[1]);
    close_fd(&out[0]);
    close_fd(&out[1]);
    free_env(env, kept);
    free(p);
    return -1;
}

/* ---- ending the child ------------------------------------------------- */

static void kill_and_reap(process *p)
{
    if (p->pid <= 0)
        return;
    kill(-p->pid, SIGKILL);
    kill(p->pid, SIGKILL);
    while (waitpid(p->pid, &p->status, 0) < 0 && errno == EINTR)
        ;
    p->pid = 0;
}

/* Waits up to `grace` seconds for the child to exit; 1 when it did. */
static int await_exit(process *p, double grace)
{
    const double deadline = now() + grace;
    double nap = 1e-4;
    for (;;) {
        const pid_t r = waitpid(p->pid, &p->status, WNOHANG);
        if (r == p->pid || (r < 0 && errno != EINTR)) {
            p->pid = 0;
            return 1;
        }
        if (now() >= deadline)
            return 0;
        sleep_seconds(nap);
        nap = fmin(2.0 * nap, 0.01);
    }
}

/* "exited with status 3", "was killed by signal 9", into buf. */
static const char *exit_text(const process *p, char *buf, size_t size)
{
    if (WIFEXITED(p->status))
        snprintf(buf, size, "the process exited with status %d%s",
                 WEXITSTATUS(p->status),
                 WEXITSTATUS(p->status) == 127
                 ? " (127: the shell found no such command)" : "");
    else if (WIFSIGNALED(p->status))
        snprintf(buf, size, "the process was killed by signal %d",
                 WTERMSIG(p->status));
    else
        snprintf(buf, size, "the process ended");
    return buf;
}

/* The child closed its output (or its input) during a sample: it is
 * given a moment to exit, then killed; msg says which. */
static int child_gone(process *p, const char *when, char *msg, size_t size)
{
    char how[128];
    if (await_exit(p, fmin(p->timeout, 1.0)))
        snprintf(msg, size, "%s %s", exit_text(p, how, sizeof how), when);
    else {
        kill_and_reap(p);
        snprintf(msg, size, "the process closed its output %s (killed)",
                 when);
    }
    return -1;
}

/* A protocol violation: the child is killed, msg says why. */
static int violation(process *p, char *msg, size_t size, const char *fmt,
                     const char *text)
{
    char q[FU_INI_QUOTE_MAX];
    kill_and_reap(p);
    snprintf(msg, size, fmt, fu_ini_quote(text, q));
    return -1;
}

void fu_process_close(void *impl)
{
    process *p = impl;
    if (p == NULL)
        return;
    close_fd(&p->to);     /* end of file: a well-behaved child exits */
    close_fd(&p->from);
    if (p->pid > 0 && !await_exit(p, p->timeout))
        kill_and_reap(p);
    free(p);
}

/* ---- one sample ------------------------------------------------------- */

/* write() with SIGPIPE blocked in this thread: a child that is gone gives
 * EPIPE, and the SIGPIPE raised is taken off (unless one was pending
 * before), so that it is never delivered. */
static ssize_t write_no_sigpipe(int fd, const char *buf, size_t n)
{
    sigset_t pipe_set, old, pending;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    sigemptyset(&pending);
    sigpending(&pending);
    const int was_pending = sigismember(&pending, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
    const ssize_t w = write(fd, buf, n);
    const int e = errno;
    if (w < 0 && e == EPIPE && !was_pending) {
        const struct timespec zero = { 0, 0 };
        while (sigtimedwait(&pipe_set, NULL, &zero) < 0 && errno == EINTR)
            ;
    }
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    errno = e;
    return w;
}

/* Output the child wrote before it was asked: a second line for the last
 * sample, or a banner. 1 when there is some (or end of file), 0 not. */
static int unasked(process *p)
{
    if (p->len > 0)
        return 1;
    struct pollfd pf = { p->from, POLLIN, 0 };
    return poll(&pf, 1, 0) > 0;
}

/* Reads into p->buf until it holds a line, by the deadline. 1: a line;
 * 0: end of file; -1: timeout; -2: a line too long. */
static int fill_line(process *p, double deadline)
{
    for (;;) {
        if (memchr(p->buf, '\n', p->len))
            return 1;
        if (p->len == sizeof p->buf)
            return -2;
        struct pollfd pf = { p->from, POLLIN, 0 };
        const int r = poll(&pf, 1, poll_ms(deadline));
        if (r < 0 && errno == EINTR)
            continue;
        if (r == 0)
            return -1;
        const ssize_t got = read(p->from, p->buf + p->len,
                                 sizeof p->buf - p->len);
        if (got == 0)
            return 0;
        if (got < 0) {
            if (errno == EINTR || errno == EAGAIN)
                continue;
            return 0;
        }
        p->len += (size_t)got;
    }
}

/* Takes the first line (without its newline) out of p->buf into line. */
static void take_line(process *p, char *line)
{
    const char *nl = memchr(p->buf, '\n', p->len);
    const size_t n = (size_t)(nl - p->buf);
    memcpy(line, p->buf, n);
    line[n] = '\0';
    p->len -= n + 1;
    memmove(p->buf, nl + 1, p->len);
}

/* Writes all of text by the deadline: 0; -1 timeout; -2 the child's end
 * is closed. */
static int send_all(process *p, const char *text, size_t n, double deadline)
{
    while (n > 0) {
        const ssize_t w = write_no_sigpipe(p->to, text, n);
        if (w > 0) {
            text += w;
            n -= (size_t)w;
            continue;
        }
        if (w < 0 && errno == EPIPE)
            return -2;
        if (w < 0 && errno != EAGAIN && errno != EINTR)
            return -2;
        struct pollfd pf = { p->to, POLLOUT, 0 };
        const int r = poll(&pf, 1, poll_ms(deadline));
        if (r == 0)
            return -1;
    }
    return 0;
}

/* The answer line as u: one plain decimal number, blanks around it. */
static int parse_answer(process *p, char *line, double *u, char *msg,
                        size_t size)
{
    char *text = fu_ini_trim(line);
    if (*text == '\0')
        return violation(p, msg, size, "answered an empty line%s: expected "
                         "one number", "");
    int fields = 0;
    for (const char *c = text; *c;) {
        while (*c == ' ' || *c == '\t')
            c++;
        if (*c)
            fields++;
        while (*c && *c != ' ' && *c != '\t')
            c++;
    }
    if (fields > 1)
        return violation(p, msg, size, "answered '%s': more than one value "
                         "on the line, expected one number", text);
    const char *why = fu_ini_parse_real(text, u);
    if (why != NULL) {
        char fmt[256];
        snprintf(fmt, sizeof fmt, "answered '%%s': %s (one number u per "
                 "line)", why);
        return violation(p, msg, size, fmt, text);
    }
    return 0;
}

int fu_process_update(void *impl, double t, const double *y, int n,
                      double *u, char *msg, size_t size)
{
    process *p = impl;
    char line[LINE_MAX_BYTES + 1];
    if (unasked(p)) {
        const int r = fill_line(p, now());
        if (r == 0 && p->len == 0)
            return child_gone(p, "before this sample", msg, size);
        if (r == 1)
            take_line(p, line);
        else
            snprintf(line, sizeof line, "%.*s", (int)p->len, p->buf);
        return violation(p, msg, size, "wrote '%s' before being asked: one "
                         "line per sample, holding one number", line);
    }
    char out[32 * (FU_CONTROLLER_NSTATE + 1) + 2];
    int len = snprintf(out, sizeof out, "%.17g", t);
    for (int i = 0; i < n && i < FU_CONTROLLER_NSTATE; i++)
        len += snprintf(out + len, sizeof out - (size_t)len, " %.17g", y[i]);
    len += snprintf(out + len, sizeof out - (size_t)len, "\n");
    const double deadline = now() + p->timeout;
    const int sent = send_all(p, out, (size_t)len, deadline);
    if (sent == -2)
        return child_gone(p, "before reading this sample", msg, size);
    const int got = sent == 0 ? fill_line(p, deadline) : -1;
    if (got == -1) {
        kill_and_reap(p);
        snprintf(msg, size, "no answer within [input] timeout = %g s (the "
                 "process was killed)", p->timeout);
        return -1;
    }
    if (got == -2)
        return violation(p, msg, size, "answered a line longer than 4095 "
                         "bytes%s", "");
    if (got == 0)
        return child_gone(p, "before answering", msg, size);
    take_line(p, line);
    return parse_answer(p, line, u, msg, size);
}
