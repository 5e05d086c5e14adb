/* Mathematical constants the library's modules share (private). C11's
 * <math.h> has no pi; M_PI is POSIX's XSI option, not always there. */
#ifndef FU_MATHCONST_H
#define FU_MATHCONST_H

#define FU_PI 3.14159265358979323846

#endif
