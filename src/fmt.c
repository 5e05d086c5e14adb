/* Exact "%.*g" formatting (see furuta/fmt.h).
 *
 * A finite x != 0 is m * 2^e with 2^63 <= m < 2^64. For prec digits we
 * scale it to V = x * 10^q, q = prec - 1 - k, where k (from the binary
 * exponent) is floor(log10 x) or one less, so that 10^(prec-1) <= V <
 * 10^(prec+1). The prec digits are V rounded to an integer, or V/10 rounded
 * when V has prec + 1 digits.
 *
 * 10^q comes from a table: 10^q = (T + f) * 2^s with T a 128-bit integer
 * whose top bit is set and 0 <= f < 1 (T is 10^q truncated, computed once
 * with exact big-integer arithmetic). The product P = m * T (192 bits) is
 * exact, so V = (P + m f) * 2^-r: the computed V underestimates the true one
 * by less than m < 2^64 units of P, which is under 1/4 of the last bit of
 * the 64-bit fraction we look at (r >= 130 since V < 2^60), and by exactly
 * nothing when T is exact (0 <= q <= 55). The fraction therefore decides
 * the rounding except when its top 64 bits are one below the halfway
 * point (or, dropping a digit, 4.99..9): then the true value may be a tie.
 * A tie is recognised exactly (x * 10^q' = n + 1/2 needs 5^-q' to divide
 * m and the powers of two to match) and rounded to even, as glibc does;
 * anything else there (a non-tie within 2^-64 of one: none in 10^8
 * random tests) goes to snprintf. With T exact the fraction is exact and ties are seen
 * directly. Then %g's rules: f-style when -4 <= X < prec (X the exponent
 * of the rounded value), e-style otherwise, trailing zeros removed. */
#include "furuta/fmt.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

static int clamp_precision(int prec)
{
    return prec < 1 ? 1 : prec > 17 ? 17 : prec;
}

/* The fast path needs 128-bit integers and a little-endian word layout
 * (digits_text); elsewhere snprintf does it all. */
#if defined(__SIZEOF_INT128__) && defined(__BYTE_ORDER__) \
    && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__

__extension__ typedef unsigned __int128 u128;

/* The table of 10^q, Q_MIN <= q <= Q_MAX, and its entry type pow10_entry
 * (fmt_pow10.h): computed at build time with exact big-integer arithmetic
 * by fmt_pow10_gen.c, so that no process pays for it (building it at the
 * first call was about 560,000 instructions, a third of a short run's). */
#include "fmt_pow10.h"

/* --- the digits --- */

static const uint64_t pow10_u64[19] = {
    1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
    10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
    100000000000ull, 1000000000000ull, 10000000000000ull,
    100000000000000ull, 1000000000000000ull, 10000000000000000ull,
    100000000000000000ull, 1000000000000000000ull,
};

/* floor(e2 * log10(2)) for -1100 <= e2 <= 1100 (78913 / 2^18 is close
 * enough there); the division floors for negative e2 too. */
static int floor_log10_pow2(int e2)
{
    const int32_t t = e2 * 78913;
    return t >= 0 ? t >> 18 : -((-t + (1 << 18) - 1) >> 18);
}

/* The eight decimal digits of n < 10^8 as byte values 0..9, the first in
 * the lowest byte, by splitting in parallel lanes of one word: 4 + 4 digits
 * in 32-bit lanes, then 2 + 2 in 16-bit lanes, then 1 + 1 in bytes. The
 * multiply-shifts divide exactly in their ranges (x * 5243 >> 19 = x / 100
 * for x < 10^4, x * 103 >> 10 = x / 10 for x < 100) and no lane carries
 * into the next. */
static uint64_t eight_digits(uint32_t n)
{
    const uint32_t hi = n / 10000, lo = n - hi * 10000;
    uint64_t v = hi | (uint64_t)lo << 32;
    uint64_t t = (v * 5243 >> 19) & 0x0000007f0000007full;
    v = t | (v - t * 100) << 16;
    t = (v * 103 >> 10) & 0x000f000f000f000full;
    return t | (v - t * 10) << 8;
}

/* The digits of d < 10^17 as text in dig[7..23], right-aligned (the
 * last at dig[23]), dig[24..47] zeros; returns how many of the last
 * `digits` of them are not trailing zeros. */
static int digits_text(char dig[48], uint64_t d, int digits)
{
    const uint64_t hi = d / 100000000;
    const uint64_t w2 = eight_digits((uint32_t)(d - hi * 100000000));
    const uint64_t top = hi / 100000000;
    const uint64_t w1 = eight_digits((uint32_t)(hi - top * 100000000));
    const uint64_t ascii = 0x3030303030303030ull;
    int zeros;
    if (w2)
        zeros = __builtin_clzll(w2) / 8;
    else if (w1)
        zeros = 8 + __builtin_clzll(w1) / 8;
    else
        zeros = 16;
    dig[7] = (char)('0' + top);
    const uint64_t t1 = w1 | ascii, t2 = w2 | ascii;
    memcpy(dig + 8, &t1, 8);
    memcpy(dig + 16, &t2, 8);
    memset(dig + 24, 0, 24);
    return digits - zeros;
}

/* Is x = m * 2^e times 10^q exactly n + 1/2 for an integer n? Only when
 * q < 0: 2x = (2n + 1) 2^-q 5^-q, so 5^-q divides m (hence -q <= 22) and
 * m's power of two times 2^(e+1) is 2^-q. */
static int is_decimal_tie(uint64_t m, int e, int q)
{
    if (q >= 0 || q < -22)
        return 0;
    uint64_t five = 1;
    for (int i = 0; i < -q; i++)
        five *= 5;
    /* (Where it is asked, within 2^-64 of n + 1/2, the first condition
     * implies the second; checking both keeps the predicate exact on its
     * own.) */
    return m % five == 0 && __builtin_ctzll(m) + e + 1 == -q;
}

/* %g's layout of the rounded value d * 10^(X - prec + 1), d of prec
 * digits, after the sign at p. The copies are of fixed sizes (what
 * follows the text's NUL in buf is scratch); none goes past buf[26]. */
static int layout_g(char *buf, char *p, uint64_t d, int prec, int X)
{
    char dig[48];
    const int nd = digits_text(dig, d, prec);
    const char *s = dig + 24 - prec;
    if (X >= -4 && X < prec) {
        if (X >= 0) {
            memcpy(p, s, 17);
            p += X + 1;
            if (nd > X + 1) {
                *p = '.';
                if (X < 8)
                    memcpy(p + 1, s + X + 1, 16);
                else
                    memcpy(p + 1, s + X + 1, 8);
                p += nd - X;
            }
        } else {
            memcpy(p, "0.000000", 8);
            p += 1 - X;
            memcpy(p, s, 17);
            p += nd;
        }
    } else {
        p[0] = s[0];
        p[1] = '.';
        memcpy(p + 2, s + 1, 16);
        p += nd > 1 ? nd + 1 : 1;
        *p++ = 'e';
        *p++ = X < 0 ? '-' : '+';
        if (X < 0)
            X = -X;
        if (X >= 100) {
            *p++ = (char)('0' + X / 100);
            X %= 100;
        }
        p[0] = (char)('0' + X / 10);
        p[1] = (char)('0' + X % 10);
        p += 2;
    }
    *p = '\0';
    return (int)(p - buf);
}

enum { ROUND_DOWN, ROUND_UP, ROUND_TIE, ROUND_UNKNOWN };

/* How to round V (integer part ip, next 64 bits frac, rest != 0 when bits
 * below are set; V underestimated by < 1/4 of frac's last bit unless
 * exact) to prec digits, dropping `drop` (0 or 1) digits of ip. */
static int rounding(uint64_t ip, uint64_t frac, int rest, int exact,
                    int drop)
{
    const uint64_t half = 1ull << 63;
    if (!drop) {
        if (frac > half)
            return ROUND_UP;
        if (frac == half)
            return exact && !rest ? ROUND_TIE : ROUND_UP;
        if (frac < half - 1 || exact)
            return ROUND_DOWN;
        return ROUND_UNKNOWN;
    }
    const uint64_t r10 = ip % 10;
    if (r10 > 5)
        return ROUND_UP;
    if (r10 == 5)
        return exact && !rest && frac == 0 ? ROUND_TIE : ROUND_UP;
    if (r10 < 4 || frac != UINT64_MAX || exact)
        return ROUND_DOWN;
    return ROUND_UNKNOWN;
}

int fu_fmt_g_fast(char *buf, double x, int prec)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    char *p = buf + (bits >> 63);
    buf[0] = '-';
    const int bexp = (int)(bits >> 52) & 0x7ff;
    uint64_t m = bits & ((1ull << 52) - 1);
    if (bexp == 0x7ff || (bexp == 0 && m == 0)) {
        const char *word = bexp == 0 ? "0" : m ? "nan" : "inf";
        const size_t len = strlen(word);
        memcpy(p, word, len + 1);
        return (int)(p - buf) + (int)len;
    }
    prec = clamp_precision(prec);

    int e;
    if (bexp) {
        m |= 1ull << 52;
        e = bexp - 1075;
    } else {
        e = -1074;
    }
    const int lz = __builtin_clzll(m);
    m <<= lz;
    e -= lz;                                    /* x = m 2^e, m >= 2^63 */
    const int k = floor_log10_pow2(e + 63);
    const int q = prec - 1 - k;
    const pow10_entry *t = &pow10_table[q - Q_MIN];

    const u128 lo = (u128)m * t->lo, hi = (u128)m * t->hi;
    const u128 mid = (hi & UINT64_MAX) + (lo >> 64);
    const uint64_t p0 = (uint64_t)lo, p1 = (uint64_t)mid;
    const uint64_t p2 = (uint64_t)(hi >> 64) + (uint64_t)(mid >> 64);
    const int sh = -(e + t->exp2) - 128;         /* V = P 2^-(128 + sh) */
    if (sh < 1 || sh > 63)
        return -1;                              /* cannot happen */
    const uint64_t ip = p2 >> sh;
    if (ip < pow10_u64[prec - 1] - 1)
        return -1;                              /* cannot happen */
    const uint64_t frac = p2 << (64 - sh) | p1 >> sh;
    const int rest = (p1 << (64 - sh) | p0) != 0;
    const int drop = ip >= pow10_u64[prec];

    uint64_t d = drop ? ip / 10 : ip;
    switch (rounding(ip, frac, rest, t->exact, drop)) {
    case ROUND_DOWN:
        break;
    case ROUND_UP:
        d++;
        break;
    case ROUND_UNKNOWN:
        if (!is_decimal_tie(m, e, q - drop))
            return -1;
        /* fall through */
    case ROUND_TIE:
        d += d & 1;
        break;
    }
    int X = k + drop;
    if (d == pow10_u64[prec]) {
        d = pow10_u64[prec - 1];
        X++;
    }
    return layout_g(buf, p, d, prec, X);
}

#else

int fu_fmt_g_fast(char *buf, double x, int prec)
{
    (void)buf;
    (void)x;
    (void)prec;
    return -1;
}

#endif

int fu_fmt_g(char *buf, double x, int prec)
{
    prec = clamp_precision(prec);
    const int n = fu_fmt_g_fast(buf, x, prec);
    return n >= 0 ? n : snprintf(buf, FU_FMT_BUF, "%.*g", prec, x);
}
