/* Internal: Gauss-Legendre rules on [0, 1], generated at build time. */
#ifndef TT_CORE_QUADRATURE_H
#define TT_CORE_QUADRATURE_H

extern const double tt_gauss_nodes[];
extern const double tt_gauss_weights[];

/* The n-node rule starts at index n(n-1)/2 of both tables (1 <= n <= 64). */
static inline const double *tt_gauss_rule_nodes(int n)
{
    return tt_gauss_nodes + n * (n - 1) / 2;
}

static inline const double *tt_gauss_rule_weights(int n)
{
    return tt_gauss_weights + n * (n - 1) / 2;
}

#endif
