/* libFuzzer harness: arbitrary bytes as the doubles and ints of every public
 * call (poses, walls, points, segments and options as given: NaN, Inf,
 * denormals, huge values, NULL options all reachable).  The shapes are mapped into the range (README,
 * "The range": sizes 1e-50 to 1e50, a/b to EGG_MAX_ASPECT, K to EGG_MAX_K),
 * so that the search is spent on inputs a scene can have; with flag bit 4
 * they are taken as given instead, and must be refused exactly when outside
 * the range.  It aborts on a result that breaks the contract: a NaN or Inf
 * with EGG_OK, a touching flag other than 0/1, a non-unit normal, a negative
 * overlap, a pre-check that says "apart" for a pair the query finds
 * touching, a batch's gap that is not 0 for a touching pair, or a pair
 * that touches after a move within its gap.  Crashes, sanitizer reports
 * and hangs are libFuzzer's to catch.
 *   make fuzz                       (a bounded run, as in CI)
 *   build/fuzz/fuzz_api fuzz/corpus (open-ended) */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "eggcontact.h"

typedef struct input {
    double shape[6];      /* a1 b1 K1 a2 b2 K2 */
    double pose[6];       /* x1 y1 theta1 x2 y2 theta2 */
    double wall[4];       /* origin, normal */
    double tol, check_tol;
    int32_t solver, max_iter;
    uint8_t flags;        /* bit 0: pass options; 1: the batch at EGG_LEVEL_TOUCHING, 3: at EGG_LEVEL_DEPTH;
                             2: K near EGG_MAX_K; 4: shapes as given (refused outside the range);
                             all bits: metrics (slow) */
} input;

/* A gap that holds: egg 2 moved straight at egg 1 by most of it, still apart. */
static void check_gap(const egg_shape *s1, const egg_pose *q1, const egg_shape *s2, const egg_pose *q2, double gap) {
    const double dx = q1->x - q2->x, dy = q1->y - q2->y, d = hypot(dx, dy);
    egg_pose m2 = *q2;
    egg_contact moved;
    if (!(d > 0.0 && isfinite(d))) return;
    m2.x += 0.99 * gap * dx / d;
    m2.y += 0.99 * gap * dy / d;
    /* the move as made (far from the origin its rounding can make it the whole gap or more); the
       default options: a loose tol could itself find a contact 1e-8 of the sizes away */
    if (hypot(m2.x - q2->x, m2.y - q2->y) < gap && egg_penetration_query(s1, q1, s2, &m2, NULL, &moved) == EGG_OK &&
        moved.touching)
        abort();
}

/* x folded into [lo, hi] (any double, NaN and Inf included, lands somewhere). */
static double fold(double x, double lo, double hi) {
    double u;
    if (!isfinite(x)) x = 0.0;
    u = fmod(fabs(x), 1.0);
    return lo + (hi - lo) * u;
}

/* A shape in the range from three doubles: size 10^[-47, 47] (from a), aspect
   10^[0, 4] either way (from b), K in [0, EGG_MAX_K] (from K). */
static void shape_in_range(const double v[3], double out[3]) {
    const double size = pow(10.0, fold(v[0] * 1e3, -47.0, 47.0));
    const double aspect = pow(10.0, fold(v[1] * 1e3, 0.0, 4.0) * (1.0 - 1e-12));
    const double K = fold(v[2], 0.0, 1.0);
    out[0] = v[1] < 0.0 ? size / sqrt(aspect) : size * sqrt(aspect);
    out[1] = v[1] < 0.0 ? size * sqrt(aspect) : size / sqrt(aspect);
    out[2] = K < EGG_MAX_K ? K : EGG_MAX_K;
}

/* The range, as the contract states it. */
static int in_range(const double v[3]) {
    const double a = v[0], b = v[1], K = v[2];
    if (!(a >= 1e-50 && a <= 1e50 && b >= 1e-50 && b <= 1e50 && K >= 0.0 && K <= EGG_MAX_K)) return 0;
    return (a > b ? a / b : b / a) <= EGG_MAX_ASPECT;
}

static int finite_contact(const egg_contact *c) {
    const double *v = &c->overlap;
    int i;
    for (i = 0; i < 9; ++i)
        if (!isfinite(v[i])) return 0;
    return 1;
}

static void check_contact(int st, const egg_contact *c) {
    if (st != EGG_OK && st != EGG_ENOCONV && st != EGG_EMISMATCH && st != EGG_EINVAL) abort();
    if (c->status != st) abort();
    if (st == EGG_EINVAL) return;
    if (!finite_contact(c)) abort();
    if (c->touching != 0 && c->touching != 1) abort();
    if (c->overlap < 0.0) abort();
    if (c->touching && fabs(hypot(c->normal[0], c->normal[1]) - 1.0) > 1e-9) abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    input in;
    egg_shape s1, s2;
    egg_options opt;
    egg_contact c, depth;
    egg_pose q1, q2;
    int st1, st2, st, dst, t = 0, pre;
    const egg_options *o;
    memset(&in, 0, sizeof in);
    memcpy(&in, data, size < sizeof in ? size : sizeof in);
    if (!(in.flags & 16)) {
        double v[3];
        shape_in_range(in.shape, v);
        memcpy(in.shape, v, sizeof v);
        shape_in_range(in.shape + 3, v);
        memcpy(in.shape + 3, v, sizeof v);
        if (in.flags & 4) in.shape[2] = 1.0 - ldexp(1.0, -29 + (in.max_iter & 7));
    }
    st1 = egg_shape_init(&s1, in.shape[0], in.shape[1], in.shape[2]);
    st2 = egg_shape_init(&s2, in.shape[3], in.shape[4], in.shape[5]);
    if ((st1 == EGG_OK) != in_range(in.shape) || (st2 == EGG_OK) != in_range(in.shape + 3)) abort();
    if (st1 != EGG_OK) memset(&s1, 0, sizeof s1); /* a shape never made: must be refused */
    if (st2 != EGG_OK) memset(&s2, 0, sizeof s2);
    q1.x = in.pose[0]; q1.y = in.pose[1]; q1.theta = in.pose[2];
    q2.x = in.pose[3]; q2.y = in.pose[4]; q2.theta = in.pose[5];
    egg_options_default(&opt);
    opt.solver = (int)((uint32_t)in.solver % 4u); /* 3: an invalid solver */
    opt.max_iter = in.max_iter % 200; /* keep runs short; larger ones only cost time */
    opt.tol = in.tol;
    opt.check_tol = in.check_tol;
    o = (in.flags & 1) ? &opt : NULL;

    if (in.flags == 0xff) {
        egg_metrics m;
        if (egg_shape_metrics(&s1, &m) == EGG_OK) {
            const double *v = &m.area;
            int i;
            for (i = 0; i < 9; ++i)
                if (!isfinite(v[i])) abort();
        }
    }
    pre = egg_precheck(&s1, &q1, &s2, &q2);
    if (pre != 0 && pre != 1) abort();
    st = egg_touching(&s1, &q1, &s2, &q2, o, &t);
    if (st != EGG_EINVAL && t != 0 && t != 1) abort();
    st = egg_contact_query(&s1, &q1, &s2, &q2, o, &c);
    check_contact(st, &c);
    if (st != EGG_EINVAL && c.touching && pre == 0) abort(); /* a pre-check false negative */
    if ((st1 != EGG_OK || st2 != EGG_OK) && st != EGG_EINVAL) abort();
    dst = egg_penetration_query(&s1, &q1, &s2, &q2, o, &depth);
    check_contact(dst, &depth);
    if (dst != EGG_EINVAL && depth.touching && pre == 0) abort(); /* a depth for eggs certainly apart */
    st = egg_contact_query(&s1, &q1, &s2, &q2, o, &c);        /* (c again: the GP contact, for the batch below) */
    {   /* the same pair as a scene of two: the broad phase and the batch agree with it */
        const egg_shape shapes[2] = {s1, s2};
        const egg_pose poses[2] = {q1, q2};
        const int shape_of[2] = {0, 1};
        egg_pair pairs[2];
        egg_contact bc[2];
        int which[2], np = -1, nc = -1, bst;
        const int level = (in.flags & 8) ? EGG_LEVEL_DEPTH : (in.flags & 2) ? EGG_LEVEL_TOUCHING : EGG_LEVEL_CONTACT;
        const int pst = egg_broad_phase(2, shapes, 2, shape_of, poses, 0.0, pairs, 2, &np);
        if ((st == EGG_EINVAL) != (pst == EGG_EINVAL) && o == NULL) abort();
        if (pst == EGG_OK && (np < 0 || np > 1 || (np == 1 && pre == 0))) abort();
        pairs[0].i = 0;
        pairs[0].j = 1;
        bst = egg_batch_contacts(2, shapes, 2, shape_of, poses, pairs, 1, level, o, 1 + (in.flags >> 7), which,
                                 bc, 2, &nc, NULL);
        if (bst != EGG_EINVAL) {
            if (nc < 0 || nc > 1 || (nc == 1 && which[0] != 0)) abort();
            if (level == EGG_LEVEL_CONTACT && st != EGG_EINVAL) {
                if (nc != c.touching || (nc == 1 && (bc[0].overlap != c.overlap || bc[0].normal[0] != c.normal[0])))
                    abort(); /* the batch is the pair query, bit for bit */
                if (nc == 1) check_contact(bst, &bc[0]);
            }
            if (level == EGG_LEVEL_DEPTH && dst != EGG_EINVAL) {
                if (nc != depth.touching || (nc == 1 && memcmp(&bc[0], &depth, sizeof depth) != 0))
                    abort(); /* the depth level is the penetration query, bit for bit */
            }
        }
        {   /* the gaps' call, and the hinted one with hints of any value (the wall's numbers, as
               they are or as directions) and then with those it wrote: the batch's answer, and
               a gap that holds; then warm, with the hints written by a warm call: with the
               default options, the depth's answer to its accuracy (README) */
            double hints[EGG_HINT_DOUBLES];
            int h;
            for (h = 0; h < EGG_HINT_DOUBLES; ++h)
                hints[h] = !(in.flags & 32) ? in.wall[h % 4] : h % 2 ? sin(in.wall[h / 2]) : cos(in.wall[h / 2]);
            for (h = 0; h < 5; ++h) {
                egg_contact gc[2];
                int gw[2], gn = -1;
                double gap = -1.0;
                const int warm = h >= 3;
                const int gst = h == 0 ? egg_batch_contacts_gaps(2, shapes, 2, shape_of, poses, pairs, 1, level, o, 1,
                                                                 gw, gc, 2, &gn, NULL, &gap)
                                       : egg_batch_contacts_hinted(2, shapes, 2, shape_of, poses, pairs, 1, level, o,
                                                                   1, gw, gc, 2, &gn, NULL, &gap, hints, warm);
                /* (warm is another search: where one of the two reports a sub-search that did
                   not converge, EGG_ENOCONV, the other may have proved its answer, EGG_OK; the
                   answers are compared below.  E.g. a K = 0.9999 egg on an ellipse: the whole
                   search 3268 evaluations and EGG_ENOCONV, from the answer's hint 6 and EGG_OK,
                   the depths 6e-16 apart) */
                if (gst != bst && !(warm && (gst == EGG_OK || gst == EGG_ENOCONV) &&
                                    (bst == EGG_OK || bst == EGG_ENOCONV)))
                    abort();
                if (warm && bst != EGG_EINVAL && o == NULL && level == EGG_LEVEL_DEPTH) {
                    const double bmin = fmin(s1.b, s2.b);
                    if (gn != nc && (gn == 1 ? gc[0].overlap : bc[0].overlap) > 1e-9 * bmin) abort();
                    /* (the normal only below half the smaller b: a deeper pair's minimum can be
                       flat to the last digit, a tie, where any of its directions is an answer:
                       README, "At ties"; e.g. an egg of 1e-47 inside one of 1e43, centres 1e-307
                       apart) */
                    if (gn == 1 && nc == 1 &&
                        (fabs(gc[0].overlap - bc[0].overlap) > 2e-9 * bmin + 2e-6 * bc[0].overlap ||
                         (bc[0].overlap < 0.5 * bmin && (fabs(gc[0].normal[0] - bc[0].normal[0]) > 1e-6 ||
                                                         fabs(gc[0].normal[1] - bc[0].normal[1]) > 1e-6))))
                        abort(); /* warm: the cold contact to the depth's accuracy */
                } else if (!warm && bst != EGG_EINVAL &&
                           (gn != nc || (nc == 1 && memcmp(&gc[0], &bc[0], sizeof bc[0]) != 0)))
                    abort(); /* the batch's contacts, to the bit */
                if (gst != EGG_EINVAL && (!(gap >= 0.0) || !isfinite(gap) || (gn == 1 && gap != 0.0))) abort();
                if (gst != EGG_EINVAL && dst == EGG_OK && gap > 1e-6 * (s1.rbound + s2.rbound))
                    check_gap(&s1, &q1, &s2, &q2, gap);
            }
        }
    }
    st = egg_wall_query(&s1, &q1, in.wall, in.wall + 2, o, &c);
    check_contact(st, &c);
    /* the wall's numbers as a point and as a segment's two ends; a point
       inside the egg is a contact, one outside its bounding circle is not */
    st = egg_point_query(&s1, &q1, in.wall, o, &c);
    check_contact(st, &c);
    if (st != EGG_EINVAL && c.touching && hypot(in.wall[0] - q1.x, in.wall[1] - q1.y) > s1.rcheck) abort();
    st = egg_segment_query(&s1, &q1, in.wall, in.wall + 2, o, &c);
    check_contact(st, &c);
    if (egg_strerror(st) == NULL || egg_strerror((int)in.max_iter) == NULL) abort();
    return 0;
}
