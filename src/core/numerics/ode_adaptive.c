/* The adaptive default: Dormand-Prince 5(4) while the run is not stiff (it
 * is the cheaper method there), ROS34PW2 from the moment Dormand-Prince's
 * stages show it is held at its stability boundary, and back when the
 * implicit steps would be stable for the explicit method again. */
#include "numerics/ode_adaptive.h"
#include "numerics/ode.h"
#include "numerics/rosenbrock.h"

tt_status tt_ode_auto_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                              double atol, double *h, int *stiff, tt_error *err)
{
    while (*t < t_end) {
        int switched = 0;
        const tt_status st =
            *stiff ? tt_ode_ros_advance(p, t, y, t_end, rtol, atol, h, 1, &switched, err)
                   : tt_ode_dp5_advance(p, t, y, t_end, rtol, atol, h, 1, &switched, err);
        if (st != TT_OK || !switched)
            return st;
        *stiff = !*stiff;
        if (p->stats)
            ++*(*stiff ? &p->stats->to_implicit : &p->stats->to_explicit);
    }
    return TT_OK;
}
