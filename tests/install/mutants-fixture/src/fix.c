/* The fixture of tests/install/mutants.sh. Not mutated: this comment with
 * a <= b, x + y and return 0; the preprocessor lines; string literals. */
#include <stdio.h>
#define TWICE(x) ((x) + (x) > 0 \
                  ? 1 : 0)

int clamp(int x, int lo, int hi);
double scale(const double *v, int n);
int check(int a, int b);
double count_up(double x);
int pick(int k);
int count_names(void);
double half_neg(int x);

/* x < lo -> x <= lo is equivalent: both return lo at x == lo. */
int clamp(int x, int lo, int hi)
{
    if (x < lo)
        return lo;
    return x > hi ? hi : x;
}

/* Untested by the fixture's tests: its mutants survive. */
double scale(const double *v, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += v[i] * 2.5;
    return s;
}

int check(int a, int b)
{
    printf("a + b <= %d\n", a + b); // a comment: c - d
    if (a == b && a != 0)
        return 0;
    return -1;
}

/* x += 1.0 -> x -= 1.0 never ends. */
double count_up(double x)
{
    while (x != 10.0)
        x += 1.0;
    return x;
}

/* case 0 -> case 1 does not compile (a duplicate case label). */
int pick(int k)
{
    switch (k) {
    case 0: return 5;
    case 1: return 7;
    default: return 9;
    }
}

/* Not mutated: the pointer declarators, the index in sizeof names[0], the
 * unary minus after the cast. */
int count_names(void)
{
    static const char *names[] = { "a", "b" };
    return (int)(sizeof names / sizeof names[0]);
}

double half_neg(int x)
{
    return (double)-x * 0.5;
}
