/* fu_linalg_place refuses (-1) a result that is not finite: a wanted
 * polynomial with an infinite or NaN coefficient, on a pair that is
 * perfectly controllable (the double integrator, where l = (c0, c1) by
 * hand, checked first). Written for a
 * mutant of tools/mutants that survived: the final all_finite(l) check's
 * -1 made 0. */
#include <math.h>

#include "check.h"
#include "furuta/linalg.h"

int main(void)
{
    const double a[4] = { 0, 1, 0, 0 }, b[2] = { 0, 1 };
    double l[2];
    const double ok[3] = { 9, 4.2, 1 };
    CHECK(fu_linalg_place(2, a, b, ok, l) == 0);
    CHECK_CLOSE(l[0], 9, 1e-15, 0);
    CHECK_CLOSE(l[1], 4.2, 1e-15, 0);
    const double bad[][3] = {
        { INFINITY, 4.2, 1 }, { 9, -INFINITY, 1 }, { NAN, 4.2, 1 },
        { 9, NAN, 1 },
    };
    for (unsigned i = 0; i < sizeof bad / sizeof bad[0]; i++)
        CHECK(fu_linalg_place(2, a, b, bad[i], l) == -1);
    return check_done();
}
