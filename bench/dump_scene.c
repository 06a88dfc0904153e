/* A scene from a LIGGGHTS dump (dump custom ... id type x y f_eggTheta, the
 * last frame) through egg_broad_phase and egg_batch_contacts: candidate
 * pairs, touching pairs, the overlaps relative to the smaller b, and (with
 * --count, under callgrind) one batch call per level for instruction
 * counts of a DEM-realistic scene (make study's samples: about 1% overlaps).
 *   egg_dump_scene DUMP a1 b1 K1 [a2 b2 K2 ...]
 *   valgrind --tool=callgrind --toggle-collect=measured_dump_batch egg_dump_scene --count LEVEL DUMP a1 b1 K1 ...
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eggcontact.h"

#define MAX_SHAPES 16

/* The last frame's eggs: shape index (type - 1) and pose. */
static int read_dump(const char *path, int nshapes, int **shape_of, egg_pose **poses) {
    FILE *f = fopen(path, "r");
    char line[4096];
    int n = 0, cap = 0, in_atoms = 0, col[4] = {-1, -1, -1, -1};
    if (!f) return -1;
    *shape_of = NULL;
    *poses = NULL;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "ITEM: ATOMS", 11) == 0) {
            char *tok = strtok(line + 11, " \n");
            int k = 0;
            col[0] = col[1] = col[2] = col[3] = -1;
            for (; tok; tok = strtok(NULL, " \n"), ++k) {
                if (!strcmp(tok, "type")) col[0] = k;
                if (!strcmp(tok, "x")) col[1] = k;
                if (!strcmp(tok, "y")) col[2] = k;
                if (!strcmp(tok, "f_eggTheta")) col[3] = k;
            }
            n = 0; /* a new frame */
            in_atoms = col[0] >= 0 && col[1] >= 0 && col[2] >= 0 && col[3] >= 0;
            continue;
        }
        if (strncmp(line, "ITEM:", 5) == 0) {
            in_atoms = 0;
            continue;
        }
        if (!in_atoms) continue;
        {
            double v[32];
            int k = 0;
            char *tok = strtok(line, " \n");
            for (; tok && k < 32; tok = strtok(NULL, " \n")) v[k++] = atof(tok);
            if (k <= col[0] || k <= col[1] || k <= col[2] || k <= col[3]) continue;
            if ((int)v[col[0]] < 1 || (int)v[col[0]] > nshapes) continue;
            if (n == cap) {
                cap = cap ? 2 * cap : 1024;
                *shape_of = (int *)realloc(*shape_of, (size_t)cap * sizeof(int));
                *poses = (egg_pose *)realloc(*poses, (size_t)cap * sizeof(egg_pose));
            }
            (*shape_of)[n] = (int)v[col[0]] - 1;
            (*poses)[n].x = v[col[1]];
            (*poses)[n].y = v[col[2]];
            (*poses)[n].theta = v[col[3]];
            ++n;
        }
    }
    fclose(f);
    return n;
}

/* One batch call: what callgrind counts. */
int measured_dump_batch(int n, const egg_shape *shapes, int nshapes, const int *shape_of, const egg_pose *poses,
                        const egg_pair *pairs, int np, int level, int *which, egg_contact *c, int *count);
__attribute__((noinline)) int measured_dump_batch(int n, const egg_shape *shapes, int nshapes, const int *shape_of,
                                                  const egg_pose *poses, const egg_pair *pairs, int np, int level,
                                                  int *which, egg_contact *c, int *count) {
    return egg_batch_contacts(n, shapes, nshapes, shape_of, poses, pairs, np, level, NULL, 1, which, c, np, count,
                              NULL);
}

int main(int argc, char **argv) {
    const int counting = argc > 2 && !strcmp(argv[1], "--count");
    const int level = counting ? atoi(argv[2]) : 0;
    const int first = counting ? 3 : 1;
    egg_shape shapes[MAX_SHAPES];
    int nshapes = 0, n, np = 0, count = 0, k, *shape_of, *which;
    egg_pose *poses;
    egg_pair *pairs;
    egg_contact *c;
    if (argc < first + 4 || (argc - first - 1) % 3 != 0) {
        fprintf(stderr, "usage: egg_dump_scene [--count LEVEL] DUMP a1 b1 K1 [a2 b2 K2 ...]\n");
        return 2;
    }
    for (k = first + 1; k + 2 < argc && nshapes < MAX_SHAPES; k += 3)
        if (egg_shape_init(&shapes[nshapes++], atof(argv[k]), atof(argv[k + 1]), atof(argv[k + 2])) != EGG_OK) {
            fprintf(stderr, "egg_dump_scene: shape %d refused\n", nshapes);
            return 2;
        }
    n = read_dump(argv[first], nshapes, &shape_of, &poses);
    if (n <= 0) {
        fprintf(stderr, "egg_dump_scene: no eggs in %s\n", argv[first]);
        return 1;
    }
    egg_broad_phase(n, shapes, nshapes, shape_of, poses, 0.0, NULL, 0, &np);
    pairs = (egg_pair *)malloc((size_t)(np + 1) * sizeof *pairs);
    which = (int *)malloc((size_t)(np + 1) * sizeof *which);
    c = (egg_contact *)malloc((size_t)(np + 1) * sizeof *c);
    egg_broad_phase(n, shapes, nshapes, shape_of, poses, 0.0, pairs, np, &np);
    if (counting) {
        measured_dump_batch(n, shapes, nshapes, shape_of, poses, pairs, np, level, which, c, &count);
        printf("%d\n", np);
        return 0;
    }
    for (k = EGG_LEVEL_CONTACT; k <= EGG_LEVEL_DEPTH; ++k) {
        double worst = 0.0, sum = 0.0;
        int i;
        measured_dump_batch(n, shapes, nshapes, shape_of, poses, pairs, np, k, which, c, &count);
        for (i = 0; i < count; ++i) {
            const egg_pair *p = &pairs[which[i]];
            const double b = fmin(shapes[shape_of[p->i]].b, shapes[shape_of[p->j]].b), r = c[i].overlap / b;
            worst = fmax(worst, r);
            sum += r;
        }
        printf("%s: %d eggs, %d candidate pairs, %d touching; overlap / smaller b: mean %.4f, largest %.4f\n",
               k == EGG_LEVEL_CONTACT ? "contact" : "depth  ", n, np, count, count ? sum / count : 0.0, worst);
    }
    return 0;
}
