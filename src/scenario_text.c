/* Loading a scenario held in memory (a program's own text, a string a
 * binding passes): the file loader's parse and checks, over a read-only
 * memory stream. */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "furuta/scenario.h"

int fu_scenario_load_text(const char *text, size_t len, const char *name,
                          const char *const *sets, int nsets,
                          fu_scenario *sc, fu_error *err)
{
    /* fmemopen reads a zero-length buffer as an empty stream only since
     * glibc 2.22; an empty scenario and a lone newline read the same */
    static const char empty[] = "\n";
    if (name == NULL)
        name = "<text>";
    memset(sc, 0, sizeof *sc);
    if (text == NULL && len > 0)
        return fu_error_at(err, name, 0, "no text (a null pointer) of %zu bytes",
                           len);
    if (len == 0)
        text = empty, len = 1;
    /* mode "r": the buffer is only read, whatever fmemopen's prototype says */
    FILE *in = fmemopen((void *)text, len, "r");
    if (in == NULL)
        return fu_error_code_at(err, errno == ENOMEM ? FU_ERR_NOMEM : FU_ERR_INPUT,
                                name, 0, "cannot read the text: %s",
                                strerror(errno));
    const int rc = fu_scenario_load_stream(in, name, sets, nsets, sc, err);
    fclose(in);
    return rc;
}
