/* Name tables: the names of an enumeration's values, indexed by value, and
 * the look-up both ways (private to the library; the public *_name and
 * *_parse functions of the modules are made with it). */
#ifndef FU_NAMES_H
#define FU_NAMES_H

#include <stddef.h>

typedef struct fu_names {
    const char *const *name;   /* name[v] for v in [0, n); NULL: no name */
    size_t n;
} fu_names;

/* A table over a static array of names: FU_NAMES(array). */
#define FU_NAMES(array) { (array), sizeof (array) / sizeof (array)[0] }

/* The name of value v; "?" when v is out of range or has no name. */
const char *fu_names_of(const fu_names *t, int v);

/* The value named by the len characters at name (not necessarily
 * terminated), or -1 when no value has that name. */
int fu_names_find(const fu_names *t, const char *name, size_t len);

/* The same for a terminated string; 0 and *out set, or -1 and *out
 * unchanged. */
int fu_names_parse(const fu_names *t, const char *name, int *out);

/* Writes the names in value order, "a, b, c", into buf (size > 0; cut
 * short if it does not fit), leaving out value `skip` (-1: none). */
void fu_names_join(const fu_names *t, int skip, char *buf, size_t size);

/* The modules' tables, for lists of what a key accepts. */
const fu_names *fu_friction_model_names(void);
const fu_names *fu_input_type_names(void);
const fu_names *fu_input_interp_names(void);
const fu_names *fu_measure_velocity_names(void);

#endif
