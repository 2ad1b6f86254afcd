/* Small dense symmetric matrices: Cholesky solve, Jacobi eigenvalues. */
#include "numerics/symmetric_matrix.h"

#include <math.h>
#include <string.h>


#define N_MAX TT_SYM_MAX

int tt_sym_solve(int n, const double *a, const double *b, double *x)
{
    double l[N_MAX * N_MAX];
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) {
            double s = a[i * n + j];
            for (int k = 0; k < j; ++k)
                s -= l[i * n + k] * l[j * n + k];
            if (i == j) {
                if (!(s > 0.0) || !isfinite(s))
                    return -1;
                l[i * n + i] = sqrt(s);
            } else {
                l[i * n + j] = s / l[j * n + j];
            }
        }
    for (int i = 0; i < n; ++i) { /* L y = b */
        double s = b[i];
        for (int k = 0; k < i; ++k)
            s -= l[i * n + k] * x[k];
        x[i] = s / l[i * n + i];
    }
    for (int i = n - 1; i >= 0; --i) { /* L^T x = y */
        double s = x[i];
        for (int k = i + 1; k < n; ++k)
            s -= l[k * n + i] * x[k];
        x[i] = s / l[i * n + i];
    }
    return 0;
}

void tt_sym_eigen(int n, const double *a, double *w, double *v)
{
    double m[N_MAX * N_MAX];
    memcpy(m, a, sizeof(double) * (size_t)(n * n));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            v[i * n + j] = i == j;
    for (int sweep = 0; sweep < 100; ++sweep) {
        double off = 0.0, diag = 0.0;
        for (int i = 0; i < n; ++i) {
            diag += m[i * n + i] * m[i * n + i];
            for (int j = i + 1; j < n; ++j)
                off += m[i * n + j] * m[i * n + j];
        }
        if (off <= 1e-30 * diag || off == 0.0)
            break;
        for (int p = 0; p < n; ++p)
            for (int q = p + 1; q < n; ++q) {
                const double apq = m[p * n + q];
                if (apq == 0.0)
                    continue;
                /* the rotation that zeroes m[p][q] (Golub & Van Loan 8.5) */
                const double tau = (m[q * n + q] - m[p * n + p]) / (2.0 * apq);
                const double t = (tau >= 0.0 ? 1.0 : -1.0) / (fabs(tau) + sqrt(1.0 + tau * tau));
                const double c = 1.0 / sqrt(1.0 + t * t), s = t * c;
                for (int k = 0; k < n; ++k) {
                    const double mkp = m[k * n + p], mkq = m[k * n + q];
                    m[k * n + p] = c * mkp - s * mkq;
                    m[k * n + q] = s * mkp + c * mkq;
                }
                for (int k = 0; k < n; ++k) {
                    const double mpk = m[p * n + k], mqk = m[q * n + k];
                    m[p * n + k] = c * mpk - s * mqk;
                    m[q * n + k] = s * mpk + c * mqk;
                }
                for (int k = 0; k < n; ++k) {
                    const double vkp = v[k * n + p], vkq = v[k * n + q];
                    v[k * n + p] = c * vkp - s * vkq;
                    v[k * n + q] = s * vkp + c * vkq;
                }
            }
    }
    for (int i = 0; i < n; ++i)
        w[i] = m[i * n + i];
}

void tt_sym_pseudo_inverse(int n, const double *a, double cutoff, double *inverse, double *condition)
{
    double w[N_MAX], v[N_MAX * N_MAX];
    tt_sym_eigen(n, a, w, v);
    double top = 0.0, bottom = INFINITY;
    for (int i = 0; i < n; ++i)
        top = fmax(top, w[i]);
    for (int i = 0; i < n; ++i)
        bottom = fmin(bottom, w[i]);
    *condition = bottom > cutoff * top && bottom > 0.0 ? top / bottom : INFINITY;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            double s = 0.0;
            for (int k = 0; k < n; ++k)
                if (w[k] > cutoff * top && w[k] > 0.0)
                    s += v[i * n + k] * v[j * n + k] / w[k];
            inverse[i * n + j] = s;
        }
}
