// egg-svg: the last frame of a LIGGGHTS text dump (dump custom with id type
// x y f_eggTheta) as an SVG picture: each egg outlined and filled by type,
// the box's edges drawn as walls.
//
//   egg-svg DUMP OUT.svg a1 b1 K1 [a2 b2 K2 ...]     (one shape per type)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "eggcontact.h"

namespace {

struct Atom {
    int type;
    double x, y, theta;
};

struct Frame {
    double lo[2] = {0, 0}, hi[2] = {1, 1};
    std::vector<Atom> atoms;
};

bool read_last_frame(const char *path, Frame &frame)
{
    std::ifstream in(path);
    if (!in) return false;
    std::string line;
    bool any = false;
    while (std::getline(in, line)) {
        if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
            for (int d = 0; d < 3 && std::getline(in, line); d++)
                if (d < 2) std::istringstream(line) >> frame.lo[d] >> frame.hi[d];
        } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
            // columns by name, so that any order of them works
            std::istringstream head(line.substr(11));
            std::vector<std::string> cols;
            for (std::string c; head >> c;) cols.push_back(c);
            int ct = -1, cx = -1, cy = -1, cth = -1;
            for (int k = 0; k < static_cast<int>(cols.size()); k++) {
                if (cols[k] == "type") ct = k;
                if (cols[k] == "x") cx = k;
                if (cols[k] == "y") cy = k;
                if (cols[k] == "f_eggTheta") cth = k;
            }
            if (ct < 0 || cx < 0 || cy < 0 || cth < 0) return false;
            frame.atoms.clear();
            any = true;
            while (in.peek() != 'I' && std::getline(in, line)) {
                std::istringstream row(line);
                std::vector<double> v;
                for (double d; row >> d;) v.push_back(d);
                if (static_cast<int>(v.size()) < static_cast<int>(cols.size())) continue;
                frame.atoms.push_back({static_cast<int>(v[ct]), v[cx], v[cy], v[cth]});
            }
        }
    }
    return any;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 6 || (argc - 3) % 3 != 0) {
        std::fprintf(stderr, "usage: egg-svg DUMP OUT.svg a1 b1 K1 [a2 b2 K2 ...]  (one shape per atom type)\n");
        return 2;
    }
    std::vector<egg_shape> shapes;
    for (int k = 3; k + 2 < argc; k += 3) {
        egg_shape s;
        const int status = egg_shape_init(&s, std::atof(argv[k]), std::atof(argv[k + 1]), std::atof(argv[k + 2]));
        if (status != EGG_OK) {
            std::fprintf(stderr, "egg-svg: shape %zu: %s\n", shapes.size() + 1, egg_strerror(status));
            return 2;
        }
        shapes.push_back(s);
    }
    Frame frame;
    if (!read_last_frame(argv[1], frame)) {
        std::fprintf(stderr, "egg-svg: %s holds no frame with columns type x y f_eggTheta\n", argv[1]);
        return 1;
    }
    const double w = frame.hi[0] - frame.lo[0], h = frame.hi[1] - frame.lo[1];
    const double scale = 800.0 / std::max(w, h);
    FILE *out = std::fopen(argv[2], "w");
    if (!out) {
        std::fprintf(stderr, "egg-svg: cannot write %s\n", argv[2]);
        return 1;
    }
    const char *fills[] = {"#e6a04b", "#5b8fd0", "#7cbf6a", "#c46bb0", "#d05b5b", "#8a8a8a"};
    std::fprintf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\">\n", w * scale + 20,
                 h * scale + 20);
    std::fprintf(out, "<rect x=\"10\" y=\"10\" width=\"%.2f\" height=\"%.2f\" fill=\"white\" stroke=\"black\" stroke-width=\"3\"/>\n",
                 w * scale, h * scale);
    int skipped = 0;
    for (const Atom &a : frame.atoms) {
        if (a.type < 1 || a.type > static_cast<int>(shapes.size())) {
            skipped++;
            continue;
        }
        const egg_shape &s = shapes[a.type - 1];
        const double c = std::cos(a.theta), sn = std::sin(a.theta);
        std::fprintf(out, "<polygon fill=\"%s\" stroke=\"black\" stroke-width=\"0.6\" points=\"", fills[(a.type - 1) % 6]);
        const int n = 48;
        for (int k = 0; k < n; k++) {
            // the boundary point at parameter t, about the mass centre
            const double t = 2.0 * M_PI * k / n;
            const double lx = s.a * std::cos(t) - s.xc;
            const double ly = s.b * std::sin(t) / std::sqrt(1.0 + s.K * std::cos(t));
            const double gx = a.x + c * lx - sn * ly, gy = a.y + sn * lx + c * ly;
            std::fprintf(out, "%.2f,%.2f ", 10 + (gx - frame.lo[0]) * scale, 10 + (frame.hi[1] - gy) * scale);
        }
        std::fprintf(out, "\"/>\n");
    }
    std::fprintf(out, "</svg>\n");
    std::fclose(out);
    std::printf("egg-svg: %zu eggs drawn in %s", frame.atoms.size() - skipped, argv[2]);
    if (skipped) std::printf(" (%d of a type without a shape left out)", skipped);
    std::printf("\n");
    return 0;
}
