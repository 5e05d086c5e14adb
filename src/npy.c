/* The trajectory as a NumPy .npy file (see furuta/npy.h and NumPy's
 * "format" documentation: magic, version, little-endian header length,
 * a Python dict literal padded with spaces to a multiple of 64 bytes). */
#include "furuta/npy.h"

#include <stdint.h>
#include <string.h>

/* magic (6) + version (2) + header length (2) + header: a fixed size, so
 * the header can be rewritten in place whatever the row count */
#define NPY_TOTAL 512

static int header(char *buf, size_t size, const fu_column *cols, int ncols,
                  long rows)
{
    size_t n = (size_t)snprintf(buf, size, "{'descr': [");
    for (int i = 0; i < ncols && n < size; i++)
        n += (size_t)snprintf(buf + n, size - n, "('%s', '<f8'), ",
                              fu_csv_column_name(cols[i]));
    if (n < size)
        n += (size_t)snprintf(buf + n, size - n,
                              "], 'fortran_order': False, 'shape': (%ld,), }",
                              rows);
    return n < size ? (int)n : -1;
}

static int write_header(FILE *out, const fu_column *cols, int ncols,
                        long rows)
{
    char block[NPY_TOTAL];
    const size_t len = NPY_TOTAL - 10;   /* header length field */
    char dict[NPY_TOTAL];
    const int n = header(dict, sizeof dict, cols, ncols, rows);
    if (n < 0 || (size_t)n + 1 > len)
        return -1;
    memcpy(block, "\x93NUMPY\x01\x00", 8);
    block[8] = (char)(len & 0xff);
    block[9] = (char)(len >> 8);
    memset(block + 10, ' ', len);
    memcpy(block + 10, dict, (size_t)n);
    block[NPY_TOTAL - 1] = '\n';
    return fwrite(block, 1, sizeof block, out) == sizeof block ? 0 : -1;
}

int fu_npy_begin(FILE *out, const fu_column *cols, int ncols)
{
    return write_header(out, cols, ncols, 0);
}

static void put_le64(unsigned char *b, double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    for (int i = 0; i < 8; i++)
        b[i] = (unsigned char)(bits >> (8 * i));
}

int fu_npy_write_row(FILE *out, const fu_column *cols, int ncols,
                     const fu_params *p, const fu_sample *s)
{
    unsigned char row[8 * FU_COL_COUNT];
    for (int i = 0; i < ncols; i++)
        put_le64(row + 8 * i, fu_csv_value(cols[i], p, s));
    const size_t n = 8 * (size_t)ncols;
    return fwrite(row, 1, n, out) == n ? 0 : -1;
}

int fu_npy_finish(FILE *out, const fu_column *cols, int ncols, long rows)
{
    if (fflush(out) != 0 || fseek(out, 0, SEEK_SET) != 0
        || write_header(out, cols, ncols, rows) != 0
        || fseek(out, 0, SEEK_END) != 0)
        return -1;
    return 0;
}
