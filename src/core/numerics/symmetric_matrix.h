/* Internal: small dense symmetric matrices (the normal equations of a
 * fit), row-major n x n with n <= TT_SYM_MAX. */
#ifndef TT_CORE_SYMMETRIC_MATRIX_H
#define TT_CORE_SYMMETRIC_MATRIX_H

/* Largest order the solvers take (their scratch is on the stack). */
#define TT_SYM_MAX 16

/* Solves A x = b by Cholesky; -1 if A is not positive definite. */
int tt_sym_solve(int n, const double *a, const double *b, double *x);

/* Eigen-decomposition A = V diag(w) V^T by cyclic Jacobi rotations:
 * eigenvalues w, eigenvectors in the columns of v (row-major). */
void tt_sym_eigen(int n, const double *a, double *w, double *v);

/* Pseudo-inverse of A through its eigen-decomposition, eigenvalues below
 * cutoff * max eigenvalue dropped; the condition number max/min eigenvalue
 * (infinite when one is dropped) into *condition. */
void tt_sym_pseudo_inverse(int n, const double *a, double cutoff, double *inverse, double *condition);

#endif
