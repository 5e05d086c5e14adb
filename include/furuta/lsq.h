/* Linear least squares for tall matrices, done the numerically sound way:
 * Householder QR (Golub and Van Loan, "Matrix Computations", 5.3), never
 * the normal equations, whose condition number is the square of the
 * matrix's. With the triangular factor R come the quantities a fit is
 * judged by: the diagonal of (R^T R)^-1 for standard errors, and the
 * singular values of R (those of the matrix itself) by one-sided Jacobi
 * rotations (Hestenes; Demmel and Veselic 1992: accurate to high relative
 * precision), for the condition number and the directions that the data do
 * not determine.
 *
 * Matrices are arrays of doubles; the tall m x n matrix is column-major
 * (entry (i, j) is a[j*m + i], each column contiguous, which is how the
 * Householder sweeps walk it), the small n x n ones row-major. n is at most
 * FU_LSQ_MAX. Nothing allocates, nothing prints. */
#ifndef FURUTA_LSQ_H
#define FURUTA_LSQ_H

#define FU_LSQ_MAX 10

/* Householder QR of a (m x n, column-major, m >= n >= 1), in place, with y
 * (m entries) carried along: afterwards y holds Q^T y, and r (n x n,
 * row-major) the upper triangular factor R (zeros below the diagonal).
 * A column that is zero below the diagonal gets R[j][j] = 0 (no reflection);
 * nothing fails. The contents of a are destroyed. */
void fu_lsq_qr(int m, int n, double *a, double *y, double *r);

/* Solves R x = qty[0..n-1] by back substitution (r from fu_lsq_qr, qty its
 * Q^T y): the least-squares solution of a x = y. Returns -1 (x unspecified)
 * when a diagonal entry of R is zero or the result is not finite. */
int fu_lsq_solve_r(int n, const double *r, const double *qty, double *x);

/* Solves R^T R x = b (the normal equations' matrix, from its factor R):
 * R^T w = b forward, then R x = w back. x may alias b. Returns -1 (x
 * unspecified) when R is singular or the result is not finite. */
int fu_lsq_solve_rtr(int n, const double *r, const double *b, double *x);

/* The diagonal of (R^T R)^-1 = R^-1 R^-T: d[j] is the squared norm of row
 * j of R^-1. Multiplied by the residual variance it gives the variance of
 * x[j]. Returns -1 (d unspecified) when R is singular. */
int fu_lsq_inverse_diag(int n, const double *r, double *d);

/* The singular values of the n x n matrix r (row-major; any square matrix),
 * descending in s[0..n-1], and the right singular vectors as the columns of
 * v (n x n, row-major): r v[:, k] = s[k] u_k. One-sided Jacobi: rotations
 * of column pairs until every pair is orthogonal to working precision
 * (Hestenes 1958). Returns 0, or -1 when the sweeps did not converge (at
 * most 60) or r holds a non-finite number. */
int fu_lsq_svd(int n, const double *r, double *s, double *v);

#endif
