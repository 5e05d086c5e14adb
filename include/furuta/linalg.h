/* Small dense real linear algebra for the analysis module: products,
 * solves, the matrix exponential and zero-order-hold discretisation,
 * eigenvalues, characteristic polynomials and single-input pole placement.
 *
 * Every matrix is an array of doubles in row-major order (entry (i, j) of
 * an n x m matrix is a[i*m + j]) with at most FU_LINALG_MAX rows and
 * columns: the pendulum is of order 4, and the augmented matrix of the ZOH
 * discretisation of order 4 + inputs. Nothing allocates, nothing prints; a
 * function that can fail returns 0 or -1. Outputs may alias inputs unless a
 * contract says otherwise. */
#ifndef FURUTA_LINALG_H
#define FURUTA_LINALG_H

#define FU_LINALG_MAX 8

/* a = the n x n identity. */
void fu_linalg_identity(int n, double *a);

/* c = a b for a (n x m) and b (m x p); c (n x p) may alias a or b. */
void fu_linalg_mul(int n, int m, int p, const double *a, const double *b,
                   double *c);

/* The 1-norm (largest absolute column sum) of a (n x m). */
double fu_linalg_norm1(int n, int m, const double *a);

/* Solves a x = b for x (n x nrhs) by LU factorisation with partial
 * pivoting; x may alias b. Returns -1 (x unspecified) when a pivot is
 * exactly zero or the result is not finite: callers that need to know how
 * well conditioned a is use fu_linalg_rcond. */
int fu_linalg_solve(int n, int nrhs, const double *a, const double *b,
                    double *x);

/* ainv = a^-1 (may alias a). Returns -1 as fu_linalg_solve does. */
int fu_linalg_inverse(int n, const double *a, double *ainv);

/* The reciprocal 1-norm condition number 1 / (|a|_1 |a^-1|_1), computed
 * from the explicit inverse; 0 when a is singular (or not finite). */
double fu_linalg_rcond(int n, const double *a);

/* e = exp(a), by scaling and squaring with a diagonal Pade approximant
 * (Higham, "The scaling and squaring method for the matrix exponential
 * revisited", SIAM J. Matrix Anal. Appl. 26, 2005): the [m/m] approximant
 * with the smallest m in {3, 5, 7, 9, 13} whose backward error bound at
 * |a|_1 is below the unit roundoff 2^-53; when |a|_1 > 5.37 (the bound of
 * m = 13), a is first scaled by 2^-s into that range and the result squared
 * s times. Before that, a is balanced (a diagonal similarity by powers of
 * 2, exact) when this lowers its norm: a badly scaled matrix, such as
 * A h of a stiff pendulum, would otherwise be scaled down and squared
 * needlessly, each squaring amplifying rounding errors. Diagonal approximants because they give the highest order for
 * the matrix products spent, and the denominator q(a) is then well
 * conditioned; degree 13 before scaling because it needs the fewest
 * squarings, the step that amplifies rounding errors. Returns -1 when a
 * has a non-finite entry or exp(a) overflows. */
int fu_linalg_expm(int n, const double *a, double *e);

/* Zero-order-hold discretisation of x' = a x + b u (a n x n, b n x m) over
 * a period h: phi = exp(a h) and gamma = int_0^h exp(a s) ds b, both read
 * off exp([[a, b], [0, 0]] h) (n + m <= FU_LINALG_MAX). Returns -1 as
 * fu_linalg_expm does. */
int fu_linalg_zoh(int n, int m, const double *a, const double *b, double h,
                  double *phi, double *gamma);

/* The eigenvalues re[k] + i im[k] of a (n x n): balancing (Parlett and
 * Reinsch, by powers of 2, so exact), Householder reduction to Hessenberg
 * form, then the shifted QR algorithm with Francis double shifts (EISPACK
 * hqr). Complex eigenvalues come as exact conjugate pairs. Sorted by real
 * part, ascending, then by imaginary part, descending (a pair is +, -).
 * Returns -1 (re, im unspecified) when the iteration does not converge or
 * a has a non-finite entry. */
int fu_linalg_eig(int n, const double *a, double *re, double *im);

/* The characteristic polynomial det(s I - a) = sum_k c[k] s^k, c[n] = 1
 * (c has n + 1 entries), from the Hessenberg form of a (backward stable
 * reduction, then the Hessenberg determinant recurrence). */
void fu_linalg_charpoly(int n, const double *a, double *c);

/* The monic polynomial prod_k (s - (re[k] + i im[k])) = sum_k c[k] s^k,
 * c[n] = 1. Complex roots must come in exact conjugate pairs (each root
 * with im != 0 has a partner with the same re and the opposite im); returns
 * -1 otherwise (c unspecified). */
int fu_linalg_poly_from_roots(int n, const double *re, const double *im,
                              double *c);

/* Pairs each wanted root w_k = wre[k] + i wim[k] with one of the got roots
 * (a permutation, perm[k] the index of the got root given to w_k) so that
 * the largest error |got - w_k| / |w_k| (absolute where w_k = 0) is as small
 * as possible, and returns that error. perm may be NULL. */
double fu_linalg_match_roots(int n, const double *wre, const double *wim,
                             const double *gre, const double *gim, int *perm);

/* Single-input pole placement by Ackermann's formula: the row l (n
 * entries) such that det(s I - (a - b l)) = sum_k c[k] s^k with c[n] = 1,
 * namely l = e_n^T C^-1 p(a) with the controllability matrix
 * C = [b, a b, ..., a^(n-1) b] and p the wanted polynomial. Returns -1
 * (l unspecified) when the pair is not controllable to working precision:
 * when C, its column j divided by |b|_1 rho^j (rho the 1-norm of the
 * balanced a), has a reciprocal condition number below n * DBL_EPSILON,
 * and when l is not finite (e.g. c has an infinite or NaN coefficient).
 * (Ackermann's formula is not backward stable; its error grows like
 * eps / rcond(C). For the pendulum's n = 4 it is ample.) */
int fu_linalg_place(int n, const double *a, const double *b, const double *c,
                    double *l);

#endif
