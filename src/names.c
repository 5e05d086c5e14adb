/* Name tables (see names.h). */
#include "names.h"

#include <stdio.h>
#include <string.h>

const char *fu_names_of(const fu_names *t, int v)
{
    if (v < 0 || (size_t)v >= t->n || t->name[v] == NULL)
        return "?";
    return t->name[v];
}

int fu_names_find(const fu_names *t, const char *name, size_t len)
{
    for (size_t i = 0; i < t->n; i++) {
        const char *s = t->name[i];
        if (s != NULL && strlen(s) == len && memcmp(s, name, len) == 0)
            return (int)i;
    }
    return -1;
}

int fu_names_parse(const fu_names *t, const char *name, int *out)
{
    const int v = fu_names_find(t, name, strlen(name));
    if (v < 0)
        return -1;
    *out = v;
    return 0;
}

void fu_names_join(const fu_names *t, int skip, char *buf, size_t size)
{
    size_t len = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < t->n && len < size; i++) {
        if ((int)i == skip || t->name[i] == NULL)
            continue;
        const int w = snprintf(buf + len, size - len, "%s%s",
                               len > 0 ? ", " : "", t->name[i]);
        if (w < 0)
            return;
        len += (size_t)w;
    }
}
