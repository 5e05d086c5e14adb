/* The command line's file handling (src/cli/cli_output.c) and the exit
 * statuses its errors map to: an allocation that fails in the atomic
 * opener is "out of memory", status 1 (it was 4, an output failure);
 * "-" is standard input or output, never a file named "-"; a .npy stream
 * that cannot have its header rewritten is refused. malloc is wrapped
 * (-Wl,--wrap=malloc) so that one chosen allocation fails, deterministically.
 * Usage: test_cli_output SCRATCH_DIR */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>

#include "check.h"
#include "cli_output.h"
#include "furuta/error.h"

void *__real_malloc(size_t n);
void *__wrap_malloc(size_t n);

static int fail_next_malloc;   /* the next malloc of this program fails */

void *__wrap_malloc(size_t n)
{
    if (fail_next_malloc) {
        fail_next_malloc = 0;
        return NULL;
    }
    return __real_malloc(n);
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static void test_oom(const char *dir)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/oom.csv", dir);
    fu_cli_output o;
    fu_error err;
    fu_error_clear(&err);
    fail_next_malloc = 1;   /* the temporary name's */
    CHECK(fu_cli_open_output(&o, path, &err) == -1);
    CHECK(fail_next_malloc == 0);
    CHECK(err.set && err.code == FU_ERR_NOMEM);
    CHECK(strstr(err.msg, "out of memory") != NULL);
    CHECK(fu_error_exit_status(&err) == FU_EXIT_INTERNAL);
    CHECK(fu_cli_close_output(&o, FU_CLI_DROP, &err) == 0);
    CHECK(!exists(path));

    /* and when renaming into place needs memory */
    fu_error_clear(&err);
    CHECK(fu_cli_open_output(&o, path, &err) == 0);
    fputs("x\n", o.fp);
    fail_next_malloc = 1;
    CHECK(fu_cli_close_output(&o, FU_CLI_KEEP, &err) == -1);
    CHECK(err.code == FU_ERR_NOMEM);
    CHECK(fu_error_exit_status(&err) == FU_EXIT_INTERNAL);
    CHECK(!exists(path));
}

static void test_dash(void)
{
    fu_cli_output o;
    fu_cli_input in;
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_cli_open_output(&o, "-", &err) == 0 && o.fp == stdout);
    CHECK(strcmp(o.name, "standard output") == 0);
    CHECK(fu_cli_close_output(&o, FU_CLI_KEEP, &err) == 0);
    CHECK(fu_cli_open_output(&o, NULL, &err) == 0 && o.fp == stdout);
    CHECK(fu_cli_open_input("-", &in, &err) == 0 && in.fp == stdin);
    CHECK(strcmp(in.name, "<stdin>") == 0);
    fu_cli_close_input(&in);
    CHECK(!exists("-"));
    CHECK(!err.set);
    CHECK(fu_cli_open_input("/nonexistent/x.ini", &in, &err) == -1);
    CHECK(err.code == FU_ERR_INPUT);
    CHECK(fu_error_exit_status(&err) == FU_EXIT_USAGE);
}

static void test_rewindable(const char *dir)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/append.npy", dir);
    fu_error err;
    fu_error_clear(&err);
    fu_cli_output o = { NULL, "standard output", NULL, fopen(path, "a") };
    CHECK(o.fp != NULL);
    CHECK(fu_cli_output_rewindable(&o, &err) == -1);
    CHECK(err.code == FU_ERR_OUTPUT && strstr(err.msg, "appending"));
    CHECK(fu_error_exit_status(&err) == FU_EXIT_OUTPUT);
    fclose(o.fp);

    fu_error_clear(&err);
    o.fp = fopen(path, "w");
    CHECK(fu_cli_output_rewindable(&o, &err) == 0);
    fputs("x\n", o.fp);
    CHECK(fu_cli_output_rewindable(&o, &err) == -1);
    CHECK(strstr(err.msg, "already holds 2 bytes") != NULL);
    fclose(o.fp);
    unlink(path);

    fu_error_clear(&err);
    CHECK(fu_cli_open_output(&o, path, &err) == 0);
    CHECK(o.tmp != NULL && fu_cli_output_rewindable(&o, &err) == 0);
    CHECK(fu_cli_close_output(&o, FU_CLI_PARTIAL, &err) == 0);
    snprintf(path, sizeof path, "%s/append.npy.partial", dir);
    CHECK(exists(path));
    unlink(path);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_cli_output SCRATCH_DIR\n");
        return 2;
    }
    test_oom(argv[1]);
    test_dash();
    test_rewindable(argv[1]);
    return check_done();
}
