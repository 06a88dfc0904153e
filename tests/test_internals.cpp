/* Claims inside the library that no public function shows on its own,
 * against the independent long-double reference.  C++: it includes the
 * library's own headers (src/). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

extern "C" {  // (CMocka 1.1.5's header, Debian 12's, does not say it is C)
#include <cmocka.h>
}

#include <cmath>
#include <cstdio>

#include "geometry.hpp"

extern "C" {
#include "reference.h"
}

namespace {

egg_shape shape(double a, double b, double K) {
    egg_shape s;
    assert_int_equal(egg_shape_init(&s, a, b, K), EGG_OK);
    return s;
}

/* The depth search's certificate stands on the floor: at or below every
   radius of curvature of the boundary (docs/definitions.md, "Curvature
   floor").  For the egg a = b = 1 the floor is a measured bound, (2/3)
   sqrt(1 - K), checked here densely in K up to the range's end: nearest
   (5% below) near K = 0.98, where the smallest radius over sqrt(1 - K) is
   least.  It is also kept useful: above 0.6 of the smallest radius. */
void test_curvature_floor_unit_egg(void **) {
    double nearest = 0.0, loosest = 1.0, K_nearest = 0.0;
    for (int i = 1; i <= 1000; ++i) {  // (K = 0, a circle: the floor is its radius)
        const double K = i <= 500 ? 0.99 * i / 500 : 1.0 - 0.01 * std::pow(10.0, -7.0 * (i - 500) / 500.0);
        const double k = K < EGG_MAX_K ? K : EGG_MAX_K;
        const double floor = egg::curvature_radius_floor(shape(1.0, 1.0, k));
        const double rho = static_cast<double>(ref_rho_min(1.0, 1.0, k));
        if (floor / rho > nearest) {
            nearest = floor / rho;
            K_nearest = k;
        }
        loosest = std::fmin(loosest, floor / rho);
        assert_true(floor < rho);
    }
    print_message("curvature floor, a = b = 1: at most %.4f of the smallest radius (K = %.6g), at least %.4f\n",
                  nearest, K_nearest, loosest);
    assert_true(loosest > 0.6);
}

/* Any a/b: the stretch's factor min(a, b)^3 / (a b) carries the unit
   egg's floor over (exactly, for an ellipse). */
void test_curvature_floor_shapes(void **) {
    const double aspects[] = {1e-4, 1e-3, 0.01, 0.1, 0.3, 0.5, 0.8, 1.0, 1.25, 2.0, 3.0, 10.0, 100.0, 1e3, 1e4};
    double nearest = 0.0;
    for (double ab : aspects) {
        for (int i = 0; i <= 20; ++i) {
            const double K = i == 0 ? 0.0 : i <= 12 ? 0.99 * i / 12 : 1.0 - 0.01 * std::pow(10.0, -7.0 * (i - 12) / 8.0);
            const double a = 2.0 * std::sqrt(ab), b = 2.0 / std::sqrt(ab);
            const double floor = egg::curvature_radius_floor(shape(a, b, K));
            const double rho = static_cast<double>(ref_rho_min(a, b, K));
            nearest = std::fmax(nearest, floor / rho);
            if (!(floor <= rho * (1.0 + 1e-12)))
                print_message("a/b %g K %.10g: floor %.15g above the smallest radius %.15g\n", ab, K, floor, rho);
            assert_true(floor <= rho * (1.0 + 1e-12));  // (an ellipse's floor is its radius, to the rounding)
        }
    }
    print_message("curvature floor, a/b 1e-4 to 1e4: at most %.6f of the smallest radius\n", nearest);
}

/* The depth search proves a near miss with the ceiling: at or above every
   radius of curvature (docs/definitions.md, "Curvature floor").  For the
   egg a = b = 1 it is the blunt tip's, 1 / (1 - K), checked here to be the
   largest; for any a/b the stretch's factor max(a, b)^3 / (a b) carries it
   over. */
void test_curvature_ceiling(void **) {
    const double aspects[] = {1e-4, 0.01, 0.3, 0.8, 1.0, 1.25, 3.0, 100.0, 1e4};
    double nearest = 0.0;
    for (double ab : aspects) {
        for (int i = 0; i <= 100; ++i) {
            const double K = i <= 60 ? 0.99 * i / 60 : 1.0 - 0.01 * std::pow(10.0, -7.0 * (i - 60) / 40.0);
            const double a = std::sqrt(ab), b = 1.0 / std::sqrt(ab);
            const double ceiling = egg::curvature_radius_ceiling(shape(a, b, K));
            const double rho = static_cast<double>(ref_rho_max(a, b, K));
            if (ab == 1.0) {  // the blunt tip's radius, the largest
                const double tip = 1.0 / (1.0 - K);
                if (!(rho <= tip * (1.0 + 1e-12))) print_message("K %.10g: largest radius %.15g, blunt tip %.15g\n", K, rho, tip);
                assert_true(rho <= tip * (1.0 + 1e-12));
            }
            nearest = std::fmax(nearest, rho / ceiling);
            assert_true(rho <= ceiling * (1.0 + 1e-12));
        }
    }
    print_message("curvature ceiling, a/b 1e-4 to 1e4: the largest radius is at most %.6f of it\n", nearest);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curvature_floor_unit_egg),
        cmocka_unit_test(test_curvature_floor_shapes),
        cmocka_unit_test(test_curvature_ceiling),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
