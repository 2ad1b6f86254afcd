/* The array kernels of exp, log, expm1 and sincos, written once and compiled
 * once per instruction set (vector_math_<path>.c defines TT_VM_PATH and the
 * build gives each file its flags).  Every loop is branch-free so the
 * compiler can vectorise it; the same operations in the same order on every
 * path, with no contraction into FMA, give bit-identical results on all of
 * them.  Arguments outside a kernel's main range (non-finite, overflow,
 * subnormal results, huge angles) are clamped in the vector loop and redone
 * by libm afterwards.
 *
 * Accuracy (tests/test_vector_math.c, against glibc over the contact's
 * ranges): within 2 ulp of libm for all four.  Polynomials are Taylor series
 * taken far enough that truncation is below 1e-17 relative on the reduced
 * range; the reductions are Cody-Waite with constants split so the
 * products k * C_hi are exact. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "numerics/vector_kernels.h"

#define TT_VM_CAT2(a, b) a##_##b
#define TT_VM_CAT(a, b) TT_VM_CAT2(a, b)
#define TT_VM_FN(name) TT_VM_CAT(name, TT_VM_PATH)

static inline uint64_t bits_of(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}

static inline double from_bits(uint64_t u)
{
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* x + SHIFT rounds x to an integer held in the low mantissa bits */
static const double SHIFT = 0x1.8p52;
static const double INV_LN2 = 0x1.71547652b82fep+0;
static const double LN2_HI = 0x1.62e42ff000000p-1; /* 32 bits: k LN2_HI exact */
static const double LN2_LO = -0x1.718432a1b0e26p-35;
static const double TWO_OVER_PI = 0x1.45f306dc9c883p-1;
static const double PIO2_1 = 0x1.921fb54400000p+0; /* 33 bits each */
static const double PIO2_2 = 0x1.0b4611a600000p-34;
static const double PIO2_3 = 0x1.3198a2e037073p-69;
static const uint64_t SQRT_HALF_BITS = 0x3fe6a09e667f3bcdULL;

/* Polynomials go by Estrin's scheme: pairs a + b x, then pairs of pairs
 * with x^2, x^4, x^8.  Its chain of dependent operations is about a third
 * of Horner's, and that chain, not the arithmetic, bounds a loop over the
 * 20 nodes of a piece. */
static inline double pair(double a, double b, double x)
{
    return a + b * x;
}

/* exp(r) - 1 for |r| <= ln2/2, Taylor to r^15: r + r^2 (1/2! + r/3! + ...) */
static inline double expm1_reduced(double r)
{
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double q01 = pair(pair(1.0 / 2.0, 1.0 / 6.0, r), pair(1.0 / 24.0, 1.0 / 120.0, r), r2);
    const double q23 = pair(pair(1.0 / 720.0, 1.0 / 5040.0, r), pair(1.0 / 40320.0, 1.0 / 362880.0, r), r2);
    const double q45 = pair(pair(1.0 / 3628800.0, 1.0 / 39916800.0, r),
                            pair(1.0 / 479001600.0, 1.0 / 6227020800.0, r), r2);
    const double q67 = pair(1.0 / 87178291200.0, 1.0 / 1307674368000.0, r); /* 1/14!, 1/15! */
    const double q = pair(pair(q01, q23, r4), pair(q45, q67, r4), r8);
    return r + r2 * q;
}

/* x = k ln2 + r, |r| <= ln2/2 (plus rounding); returns r and k as a
 * double, and 2^k from the bits of the rounded quotient (|k| <= 1022). */
static inline double reduce_ln2(double x, double *kd, double *two_k)
{
    const double shifted = x * INV_LN2 + SHIFT;
    *kd = shifted - SHIFT;
    const uint64_t k = bits_of(shifted) - bits_of(SHIFT);
    *two_k = from_bits((k + 1023u) << 52);
    return (x - *kd * LN2_HI) - *kd * LN2_LO;
}

void TT_VM_FN(tt_vm_exp)(const double *restrict x, double *restrict y, int n)
{
    for (int i = 0; i < n; ++i) {
        double xi = x[i];
        xi = xi < -708.0 ? -708.0 : xi;
        xi = xi > 709.0 ? 709.0 : xi;
        double kd, two_k;
        const double r = reduce_ln2(xi, &kd, &two_k);
        y[i] = two_k + two_k * expm1_reduced(r);
    }
    for (int i = 0; i < n; ++i)
        if (!(x[i] >= -708.0 && x[i] <= 709.0))
            y[i] = exp(x[i]);
}

void TT_VM_FN(tt_vm_expm1)(const double *restrict x, double *restrict y, int n)
{
    for (int i = 0; i < n; ++i) {
        double xi = x[i];
        xi = xi < -60.0 ? -60.0 : xi; /* expm1 = -1 in double from -38 down */
        xi = xi > 709.0 ? 709.0 : xi;
        double kd, two_k;
        const double r = reduce_ln2(xi, &kd, &two_k);
        const double em = expm1_reduced(r);
        /* 2^k (1 + em) - 1, ordered so nothing cancels for k <= 0 */
        y[i] = kd == 0.0 ? em : two_k * em + (two_k - 1.0);
    }
    for (int i = 0; i < n; ++i)
        if (!(x[i] <= 709.0)) /* overflow and NaN */
            y[i] = expm1(x[i]);
}

void TT_VM_FN(tt_vm_log)(const double *restrict x, double *restrict y, int n)
{
    for (int i = 0; i < n; ++i) {
        double xi = x[i];
        xi = xi >= 0x1p-1022 ? xi : 1.0; /* zero, negative, subnormal, NaN */
        xi = xi <= 0x1.fffffffffffffp1023 ? xi : 1.0;
        /* x = 2^k z with z in [sqrt(1/2), sqrt(2)); 2^63 keeps the shift logical */
        const uint64_t ix = bits_of(xi);
        const uint64_t biased = (ix - SQRT_HALF_BITS + (1ULL << 63)) >> 52; /* k + 2048 */
        const double z = from_bits(ix - ((biased - 2048u) << 52));
        const double kd = (from_bits(0x4330000000000000ULL | biased) - 0x1p52) - 2048.0;
        /* log(1 + f) = f - s (f - R), s = f/(2+f), R = 2 s^2 (1/3 + s^2/5 + ...) */
        const double f = z - 1.0;
        const double s = f / (2.0 + f);
        const double w = s * s;
        const double w2 = w * w, w4 = w2 * w2, w8 = w4 * w4;
        const double q03 = pair(pair(1.0 / 3.0, 1.0 / 5.0, w), pair(1.0 / 7.0, 1.0 / 9.0, w), w2);
        const double q47 = pair(pair(1.0 / 11.0, 1.0 / 13.0, w), pair(1.0 / 15.0, 1.0 / 17.0, w), w2);
        const double q8a = pair(pair(1.0 / 19.0, 1.0 / 21.0, w), 1.0 / 23.0, w2);
        const double q = pair(pair(q03, q47, w4), q8a, w8);
        const double R = 2.0 * w * q;
        const double log_z = f - s * (f - R);
        y[i] = kd * LN2_HI + (kd * LN2_LO + log_z);
    }
    for (int i = 0; i < n; ++i)
        if (!(x[i] >= 0x1p-1022 && x[i] <= 0x1.fffffffffffffp1023))
            y[i] = log(x[i]);
}

void TT_VM_FN(tt_vm_sincos)(const double *restrict x, double *restrict s, double *restrict c,
                            int n)
{
    for (int i = 0; i < n; ++i) {
        double xi = x[i];
        xi = fabs(xi) <= 1e5 ? xi : 0.0; /* three-part reduction exact to here */
        const double shifted = xi * TWO_OVER_PI + SHIFT;
        const double kd = shifted - SHIFT;
        const uint64_t quadrant = bits_of(shifted) & 3u;
        const double r = ((xi - kd * PIO2_1) - kd * PIO2_2) - kd * PIO2_3;
        const double w = r * r;
        /* sin r = r + r^3 (-1/3! + r^2/5! - ...) to r^17; cos r = 1 - r^2/2! + ... to r^18 */
        const double w2 = w * w, w4 = w2 * w2;
        const double ps = pair(pair(pair(-1.0 / 6.0, 1.0 / 120.0, w), pair(-1.0 / 5040.0, 1.0 / 362880.0, w), w2),
                               pair(pair(-1.0 / 39916800.0, 1.0 / 6227020800.0, w),
                                    pair(-1.0 / 1307674368000.0, 1.0 / 355687428096000.0, w), w2),
                               w4);
        const double sin_r = r + r * w * ps;
        const double pc = pair(pair(pair(1.0 / 24.0, -1.0 / 720.0, w), pair(1.0 / 40320.0, -1.0 / 3628800.0, w), w2),
                               pair(pair(1.0 / 479001600.0, -1.0 / 87178291200.0, w),
                                    pair(1.0 / 20922789888000.0, -1.0 / 6402373705728000.0, w), w2),
                               w4);
        const double cos_r = 1.0 - (0.5 * w - w * w * pc);
        const double a = (quadrant & 1u) ? cos_r : sin_r;
        const double b = (quadrant & 1u) ? sin_r : cos_r;
        s[i] = (quadrant & 2u) ? -a : a;
        c[i] = ((quadrant + 1u) & 2u) ? -b : b;
    }
    for (int i = 0; i < n; ++i)
        if (!(fabs(x[i]) <= 1e5)) {
            s[i] = sin(x[i]);
            c[i] = cos(x[i]);
        }
}
