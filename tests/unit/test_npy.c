/* The .npy writer: the file is a valid NumPy format 1.0 file (magic,
 * version, little-endian header length, header padded to a multiple of 64
 * bytes and ending in a newline, a structured dtype with one '<f8' field
 * per column, the shape rewritten with the final row count), and the data
 * are the columns' values bit for bit. Read back here without NumPy; the
 * CLI test reads it with numpy.load where NumPy is installed. */
#include "check.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/npy.h"

static const fu_params lund = {0.0033472, 0.003885234375, 0.002487890625,
                               0.097624828125, 0.003885234375};

static double get_le64(const unsigned char *b)
{
    uint64_t bits = 0;
    for (int i = 7; i >= 0; i--)
        bits = bits << 8 | b[i];
    double x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

static fu_sample sample(int i)
{
    fu_sample s = {0};
    s.t = i * 0.001;
    s.y[0] = 0.1 * i;
    s.y[1] = -1.0 / (i + 1);
    s.y[2] = 3.141592653589793 - 1e-300 * i;   /* tiny differences survive */
    s.y[3] = 4.9e-324 * i;                     /* subnormals too */
    s.tau_u = 1e300;
    s.tau_f = -0.0;
    s.mode = i % 3 - 1;
    s.u = 12.5;
    return s;
}

static void round_trip(const char *list, int nrows)
{
    fu_column cols[FU_COL_COUNT];
    int ncols;
    const char *why;
    CHECK(fu_csv_parse_columns(list, cols, &ncols, &why) == 0);
    FILE *f = tmpfile();
    CHECK(f != NULL);
    if (f == NULL)
        return;
    CHECK(fu_npy_begin(f, cols, ncols) == 0);
    for (int i = 0; i < nrows; i++) {
        const fu_sample s = sample(i);
        CHECK(fu_npy_write_row(f, cols, ncols, &lund, &s) == 0);
    }
    CHECK(fu_npy_finish(f, cols, ncols, nrows) == 0);
    const long size = ftell(f);
    rewind(f);
    unsigned char *buf = malloc((size_t)size);
    CHECK(buf != NULL && fread(buf, 1, (size_t)size, f) == (size_t)size);
    fclose(f);
    if (buf == NULL)
        return;

    CHECK(memcmp(buf, "\x93NUMPY\x01\x00", 8) == 0);
    const size_t hlen = buf[8] | (size_t)buf[9] << 8;
    CHECK((10 + hlen) % 64 == 0);
    CHECK(buf[10 + hlen - 1] == '\n');
    char header[1024] = "";
    memcpy(header, buf + 10, hlen < sizeof header - 1 ? hlen : sizeof header - 1);
    char shape[64];
    snprintf(shape, sizeof shape, "'shape': (%d,)", nrows);
    CHECK(strstr(header, shape) != NULL);
    CHECK(strstr(header, "'fortran_order': False") != NULL);
    for (int c = 0; c < ncols; c++) {
        char field[64];
        snprintf(field, sizeof field, "('%s', '<f8')",
                 fu_csv_column_name(cols[c]));
        CHECK(strstr(header, field) != NULL);
    }
    CHECK((size_t)size == 10 + hlen + (size_t)nrows * ncols * 8);
    const unsigned char *data = buf + 10 + hlen;
    for (int i = 0; i < nrows; i++) {
        const fu_sample s = sample(i);
        for (int c = 0; c < ncols; c++) {
            const double want = fu_csv_value(cols[c], &lund, &s);
            const double got = get_le64(data + 8 * ((size_t)i * ncols + c));
            if (memcmp(&got, &want, sizeof got) != 0) {
                fprintf(stderr, "row %d column %s: %.17g, want %.17g\n", i,
                        fu_csv_column_name(cols[c]), got, want);
                check_failures++;
            }
        }
    }
    free(buf);
}

int main(void)
{
    round_trip(FU_CSV_DEFAULT_COLUMNS, 0);
    round_trip(FU_CSV_DEFAULT_COLUMNS, 1000);
    round_trip("t,phi,phidot,theta,thetadot,u,tau_u,tau_f,mode,energy,p_phi",
               37);
    round_trip("mode", 5);
    return check_done();
}
