/* Compiled vector arithmetic for CVODE's serial vectors.
 *
 * Debian bookworm's SUNDIALS 6.4.1 (libsundials-dev) is built without
 * optimisation: its serial N_Vector operations are -O0 code that keeps
 * every variable on the stack (see `objdump -d` of N_VLinearSum_Serial).
 * On this model's 4-element vectors they were two thirds of the solver's
 * instructions. This module keeps SUNDIALS' serial vectors (their content,
 * ID, cloning and destruction, so the dense linear solver and the direct
 * Jacobian still accept them) and points the arithmetic operations CVODE
 * uses at versions compiled with the project.
 *
 * Every replaced operation computes the same expression, in the same order,
 * with the same special cases as SUNDIALS' serial one, so the results are
 * bit-identical (tests/unit/test_nvec.c checks each against the library on
 * random data, lengths and aliasing patterns). Only the driver uses it. */
#ifndef FURUTA_NVEC_H
#define FURUTA_NVEC_H

#include <sundials/sundials_nvector.h>

/* Replaces the arithmetic operations of the serial vector v, and so of
 * every vector later cloned from it (N_VClone copies the operations), by
 * this module's. Call it after N_VEnableFusedOps_Serial, before the vector
 * is handed to CVODE. Returns 0, or -1 (v unchanged) when v is not a
 * SUNDIALS serial vector. */
int fu_nvec_tune(N_Vector v);

#endif
