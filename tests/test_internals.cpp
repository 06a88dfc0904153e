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
#include <cstring>

#include "geometry.hpp"
#include "sincos.hpp"

extern "C" {
#include "reference.h"
}

namespace {

egg_shape shape(double a, double b, double K) {
    egg_shape s;
    assert_int_equal(egg_shape_init(&s, a, b, K), EGG_OK);
    return s;
}

/* The depth search's certificate stands on the floor, egg_shape_init's
   rcurv_min: at or below every radius of curvature of the boundary
   (docs/definitions.md, "Curvature floor").  An egg's is sampled and taken
   1% under: checked here against the reference's smallest radius densely
   in K up to the range's end and over a/b from 1e-4 to 1e4, below it and
   within 1.5% of it (kept useful: the search ends at the first descent
   below the floor). */
void test_curvature_floor(void **) {
    const double aspects[] = {1e-4, 1e-3, 0.01, 0.05, 0.1, 0.3, 0.5, 0.8, 1.0, 1.25, 2.0, 3.0, 5.0, 10.0, 20.0, 100.0, 1e3, 1e4};
    double nearest = 0.0, loosest = 1.0;
    for (double ab : aspects) {
        for (int i = 0; i <= 200; ++i) {  // (K = 0: an ellipse, whose floor is its radius)
            const double K = i <= 100 ? 0.99 * i / 100 : 1.0 - 0.01 * std::pow(10.0, -7.0 * (i - 100) / 100.0);
            const double k = K < EGG_MAX_K ? K : EGG_MAX_K;
            const double a = 2.0 * std::sqrt(ab), b = 2.0 / std::sqrt(ab);
            const double floor = egg::curvature_radius_floor(shape(a, b, k));
            const double rho = static_cast<double>(ref_rho_min(a, b, k));
            if (!(floor <= rho * (1.0 + 1e-12)) || !(floor >= 0.985 * rho))
                print_message("a/b %g K %.10g: floor %.15g, the smallest radius %.15g\n", ab, k, floor, rho);
            assert_true(floor <= rho * (1.0 + 1e-12));  // (an ellipse's floor is its radius, to the rounding)
            assert_true(floor >= 0.985 * rho);
            if (k > 0.0) {
                nearest = std::fmax(nearest, floor / rho);
                loosest = std::fmin(loosest, floor / rho);
            }
        }
    }
    print_message("curvature floor of an egg, a/b 1e-4 to 1e4, K to 1 - 1e-9: %.6f to %.6f of the smallest radius\n",
                  loosest, nearest);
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

/* A batch's chunk computes its particles' cos and sin four at a time
   (AngleMemo::ask, src/sincos.hpp), and the single queries one at a time:
   the same bits, in every quadrant, of either sign, at the quadrants' ends,
   up to the reduction's end and beyond it (libm's); within 2.5e-16 of the
   long-double values.  Particles whose memo slot another took are computed
   on demand. */
void test_angles(void **) {
    const double kQuarter = 1.57079632679489661923;
    double angles[200];
    int n = 0;
    for (int k = -40; k <= 40; ++k) angles[n++] = 0.3711 * k + 1e-3 * (k % 7);
    for (int k = -12; k <= 12; ++k) angles[n++] = kQuarter * k;
    for (int k = -12; k <= 12; ++k) angles[n++] = std::nextafter(kQuarter * k + 0.5 * kQuarter, 0.0);
    const double far[] = {0.0, -0.0, 99999.99, -99999.99, 1e5, -1e5, 3e7, -1e300, 1e-300, 6.0e4};
    for (double x : far) angles[n++] = x;
    egg::AngleMemo memo;
    for (int i = 0; i < n; ++i) memo.ask(i, angles[i]);
    memo.ask(n - 1 + egg::AngleMemo::kSlots, 1.0);  // (its slot is taken: not asked)
    memo.compute_asked();
    for (int i = 0; i < n; ++i) {
        double c, s, c1, s1;
        memo.of(i)(angles[i], &c, &s);
        egg::sincos_angle(angles[i], &c1, &s1);
        if (std::memcmp(&c, &c1, sizeof c) != 0 || std::memcmp(&s, &s1, sizeof s) != 0)
            print_message("angle %.17g: four at a time %.17g %.17g, one %.17g %.17g\n", angles[i], c, s, c1, s1);
        assert_memory_equal(&c, &c1, sizeof c);
        assert_memory_equal(&s, &s1, sizeof s);
        const long double x = angles[i];
        assert_true(std::fabs(static_cast<double>(c - std::cos(x))) <= 2.5e-16);
        assert_true(std::fabs(static_cast<double>(s - std::sin(x))) <= 2.5e-16);
    }
    double c, s;
    memo.of(n - 1 + egg::AngleMemo::kSlots)(1.0, &c, &s);  // (on demand, in the taken slot)
    assert_true(c == std::cos(1.0) || std::fabs(c - std::cos(1.0)) <= 2.5e-16);
    memo.of(n - 1)(angles[n - 1], &c, &s);  // (and the slot's first particle again)
    double c1, s1;
    egg::sincos_angle(angles[n - 1], &c1, &s1);
    assert_memory_equal(&c, &c1, sizeof c);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curvature_floor),
        cmocka_unit_test(test_curvature_ceiling),
        cmocka_unit_test(test_angles),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
