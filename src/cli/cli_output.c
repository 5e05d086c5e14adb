/* The command line's files (see cli_output.h). */
#include "cli_output.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>

int fu_cli_open_input(const char *path, fu_cli_input *in, fu_error *err)
{
    if (strcmp(path, "-") == 0) {
        in->fp = stdin;
        in->name = "<stdin>";
        return 0;
    }
    in->name = path;
    in->fp = fopen(path, "r");
    if (in->fp == NULL)
        return fu_error_at(err, path, 0, "cannot open: %s", strerror(errno));
    return 0;
}

void fu_cli_close_input(fu_cli_input *in)
{
    if (in->fp != NULL && in->fp != stdin)
        fclose(in->fp);
    in->fp = NULL;
}

static int output_failed(fu_error *err, const char *name, const char *what,
                         int errnum)
{
    return fu_error_code_set(err, FU_ERR_OUTPUT, "%s: %s: %s", name, what,
                             strerror(errnum));
}

/* PATH.tmp.XXXXXX, with the mode a new file gets (mkstemp makes it
 * private). */
static int open_temporary(fu_cli_output *o, fu_error *err)
{
    o->tmp = malloc(strlen(o->path) + sizeof ".tmp.XXXXXX");
    if (o->tmp == NULL)
        return fu_error_code_set(err, FU_ERR_NOMEM, "%s: out of memory",
                                 o->name);
    strcpy(o->tmp, o->path);
    strcat(o->tmp, ".tmp.XXXXXX");
    const int fd = mkstemp(o->tmp);
    const mode_t mask = umask(0);
    umask(mask);
    if (fd < 0 || fchmod(fd, 0666 & ~mask) != 0
        || (o->fp = fdopen(fd, "w")) == NULL) {
        output_failed(err, o->name, "cannot create", errno);
        if (fd >= 0) {
            close(fd);
            unlink(o->tmp);
        }
        free(o->tmp);
        o->tmp = NULL;
        return -1;
    }
    return 0;
}

int fu_cli_open_output(fu_cli_output *o, const char *path, fu_error *err)
{
    memset(o, 0, sizeof *o);
    if (path == NULL || strcmp(path, "-") == 0) {
        o->name = "standard output";
        o->fp = stdout;
        return 0;
    }
    o->path = o->name = path;
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        /* a device or pipe (/dev/stdout, a FIFO): nothing to replace */
        if ((o->fp = fopen(path, "w")) == NULL)
            return output_failed(err, path, "cannot open", errno);
        return 0;
    }
    return open_temporary(o, err);
}

int fu_cli_output_rewindable(const fu_cli_output *o, fu_error *err)
{
    const int fd = fileno(o->fp);
    const int flags = fcntl(fd, F_GETFL);
    if (flags >= 0 && (flags & O_APPEND))
        return fu_error_code_set(err, FU_ERR_OUTPUT, "npy output to %s, "
            "opened for appending (>>), would be corrupt: its header is "
            "completed at the end; give -o FILE.npy", o->name);
    const long at = ftell(o->fp);
    if (at < 0 || fseek(o->fp, 0, SEEK_CUR) != 0)
        return fu_error_code_set(err, FU_ERR_OUTPUT, "npy output needs a "
            "file it can seek in: give -o FILE.npy");
    struct stat st;
    if (at > 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode))
        return fu_error_code_set(err, FU_ERR_OUTPUT, "npy output to %s, "
            "which already holds %ld bytes before it, would not be a .npy "
            "file: give -o FILE.npy", o->name, at);
    return 0;
}

/* PATH or PATH.partial takes the temporary file's place. */
static int rename_into_place(fu_cli_output *o, fu_cli_outcome what,
                             fu_error *err)
{
    char *dest = malloc(strlen(o->path) + sizeof ".partial");
    if (dest == NULL)
        return fu_error_code_set(err, FU_ERR_NOMEM, "%s: out of memory",
                                 o->name);
    strcpy(dest, o->path);
    if (what == FU_CLI_PARTIAL)
        strcat(dest, ".partial");
    int rc = 0;
    if (rename(o->tmp, dest) != 0)
        rc = output_failed(err, dest, "cannot rename into place", errno);
    free(dest);
    return rc;
}

int fu_cli_close_output(fu_cli_output *o, fu_cli_outcome what,
                        fu_error *err)
{
    if (o->fp == NULL || o->fp == stdout)
        return 0;
    int rc = 0;
    if (fclose(o->fp) != 0) {
        rc = -1;
        if (what == FU_CLI_KEEP || (o->tmp != NULL && what != FU_CLI_DROP))
            output_failed(err, o->name, "writing failed", errno);
    }
    o->fp = NULL;
    if (o->tmp == NULL)
        return rc;
    if (rc == 0 && what != FU_CLI_DROP)
        rc = rename_into_place(o, what, err);
    if (rc != 0 || what == FU_CLI_DROP)
        unlink(o->tmp);
    free(o->tmp);
    o->tmp = NULL;
    return rc;
}
