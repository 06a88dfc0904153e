/* The C side of the layout test: sizeof and offsetof of every field of every
 * public struct, in declaration order, for test_fortran_layout to compare
 * with the Fortran mirrors. */
#include <stddef.h>

#include "eggcontact.h"

int egg_test_c_layout(int *out, int max);

#define PUT(v) do { if (n < max) out[n] = (int)(v); n++; } while (0)

int egg_test_c_layout(int *out, int max) {
    int n = 0;
    PUT(sizeof(egg_shape));
    PUT(offsetof(egg_shape, a)); PUT(offsetof(egg_shape, b)); PUT(offsetof(egg_shape, K));
    PUT(offsetof(egg_shape, K_over_a)); PUT(offsetof(egg_shape, inv_a2)); PUT(offsetof(egg_shape, inv_b2));
    PUT(offsetof(egg_shape, xc)); PUT(offsetof(egg_shape, rbound)); PUT(offsetof(egg_shape, rmax));
    PUT(offsetof(egg_shape, rcheck)); PUT(offsetof(egg_shape, aspect)); PUT(offsetof(egg_shape, kind));
    PUT(offsetof(egg_shape, check)); PUT(offsetof(egg_shape, rcurv_min)); PUT(offsetof(egg_shape, reserved));
    PUT(sizeof(egg_pose));
    PUT(offsetof(egg_pose, x)); PUT(offsetof(egg_pose, y)); PUT(offsetof(egg_pose, theta));
    PUT(sizeof(egg_options));
    PUT(offsetof(egg_options, solver)); PUT(offsetof(egg_options, max_iter)); PUT(offsetof(egg_options, tol));
    PUT(offsetof(egg_options, check_tol)); PUT(offsetof(egg_options, reserved));
    PUT(sizeof(egg_metrics));
    PUT(offsetof(egg_metrics, area)); PUT(offsetof(egg_metrics, xc)); PUT(offsetof(egg_metrics, J));
    PUT(offsetof(egg_metrics, perimeter)); PUT(offsetof(egg_metrics, sphericity));
    PUT(offsetof(egg_metrics, roundness)); PUT(offsetof(egg_metrics, bmax)); PUT(offsetof(egg_metrics, xm));
    PUT(offsetof(egg_metrics, rbound)); PUT(offsetof(egg_metrics, reserved));
    PUT(sizeof(egg_contact));
    PUT(offsetof(egg_contact, touching)); PUT(offsetof(egg_contact, status));
    PUT(offsetof(egg_contact, iterations)); PUT(offsetof(egg_contact, overlap));
    PUT(offsetof(egg_contact, point)); PUT(offsetof(egg_contact, normal)); PUT(offsetof(egg_contact, p1));
    PUT(offsetof(egg_contact, p2)); PUT(offsetof(egg_contact, reserved));
    PUT(sizeof(egg_pair));
    PUT(offsetof(egg_pair, i)); PUT(offsetof(egg_pair, j));
    PUT(sizeof(egg_batch_stats));
    PUT(offsetof(egg_batch_stats, pairs)); PUT(offsetof(egg_batch_stats, rejected));
    PUT(offsetof(egg_batch_stats, touching)); PUT(offsetof(egg_batch_stats, iterations));
    PUT(offsetof(egg_batch_stats, reserved));
    return n;
}

/* The C call itself, for the bit-for-bit comparison of test_fortran. */
int egg_test_c_contact(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                       egg_contact *out);
int egg_test_c_contact(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2,
                       egg_contact *out) {
    return egg_contact_query(s1, q1, s2, q2, NULL, out);
}
