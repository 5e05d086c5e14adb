/* Prints the scenario key table (src/scenario_keys.c), one key a line,
 * tab-separated, section by section, for tests/scenario/keys.py, which checks the man page,
 * the bash completion and the bad-input catalogue against it:
 *
 *     SECTION NAME KIND RANGE RANGE_DOC DEFAULT DEFAULT_KEY UNIT
 *
 * KIND and RANGE are the class names of tests/bad/generated.txt; an empty
 * field is "-". */
#include <stdio.h>

#include "scenario_keys.h"

static const char *const kind_names[] = {
    [KIND_REAL] = "real", [KIND_LONG] = "int", [KIND_BOOL] = "bool",
    [KIND_METHOD] = "method", [KIND_FRICTION] = "friction",
    [KIND_PEND_FRICTION] = "pfriction", [KIND_INPUT] = "input",
    [KIND_COLUMNS] = "columns", [KIND_ABOUT] = "about",
    [KIND_GAINS] = "gains", [KIND_FREQS] = "freqs",
    [KIND_INTERP] = "interp", [KIND_PATH] = "path",
    [KIND_VELOCITY] = "velocity",
};

static const char *const range_names[] = {
    [RANGE_ANY] = "any", [RANGE_POSITIVE] = "pos",
    [RANGE_NONNEGATIVE] = "nonneg", [RANGE_UNIT_OPEN] = "unit",
    [RANGE_AT_LEAST_1] = "ge1", [RANGE_PRECISION] = "precision",
    [RANGE_ANGLE] = "angle",
};

static const char *field(const char *s)
{
    return s != NULL && *s != '\0' ? s : "-";
}

int main(void)
{
    /* section by section, in the order describe writes them */
    for (int s = 0; s < SEC_COUNT; s++)
    for (int k = 0; k < KEY_COUNT; k++) {
        const key_spec *key = &fu_sc_keys[k];
        if (key->sec != (section)s)
            continue;
        const size_t kd = (size_t)key->kind, r = (size_t)key->range;
        if (key->name == NULL || kd >= SC_N_ELEMS(kind_names)
            || kind_names[kd] == NULL || r >= SC_N_ELEMS(range_names)
            || range_names[r] == NULL) {
            fprintf(stderr, "keys_dump: key %d: no name, or a kind or range "
                    "this program does not know\n", k);
            return 1;
        }
        printf("%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n",
               fu_sc_section_names[key->sec], key->name, kind_names[kd],
               range_names[r], field(fu_sc_range_doc(key->range)),
               field(key->dflt), field(key->dflt_key), field(key->unit));
    }
    return ferror(stdout) ? 1 : 0;
}
