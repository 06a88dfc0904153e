// egg-svg: the last frame of a LIGGGHTS text dump (dump custom with id type
// x y f_eggTheta) as an SVG picture: each egg outlined and filled by type,
// the box's edges drawn as walls.  With --chains, the force chains of the
// last frame of a dump local of compute contact/egg/local whose first three
// columns are i, j and the normal force (c_ID[1] c_ID[2] c_ID[8]): a line
// between the two mass centres of each egg-egg contact, its width in
// proportion to the force.
//
//   egg-svg [--chains CONTACTS [--chains-only]] DUMP OUT.svg a1 b1 K1 [a2 b2 K2 ...]     (one shape per type)
//
// --chains-only leaves the eggs out (a picture a tenth the size).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "eggcontact.h"

namespace {

struct Atom {
    int id, type;
    double x, y, theta;
};

struct Chain {
    int i, j;
    double fn;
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
            int cid = -1, ct = -1, cx = -1, cy = -1, cth = -1;
            for (int k = 0; k < static_cast<int>(cols.size()); k++) {
                if (cols[k] == "id") cid = k;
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
                frame.atoms.push_back({cid >= 0 ? static_cast<int>(v[cid]) : 0, static_cast<int>(v[ct]), v[cx], v[cy], v[cth]});
            }
        }
    }
    return any;
}

// The egg-egg contacts of the last frame of a dump local (i, j, fn first).
bool read_last_chains(const char *path, std::vector<Chain> &chains)
{
    std::ifstream in(path);
    if (!in) return false;
    std::string line;
    bool any = false;
    while (std::getline(in, line)) {
        if (line.rfind("ITEM: ENTRIES", 0) != 0) continue;
        chains.clear();
        any = true;
        while (in.peek() != 'I' && std::getline(in, line)) {
            std::istringstream row(line);
            double i = 0, j = 0, fn = 0;
            if (row >> i >> j >> fn && j != 0) chains.push_back({static_cast<int>(i), static_cast<int>(j), fn});
        }
    }
    return any;
}

}  // namespace

int main(int argc, char **argv)
{
    const char *chains_path = nullptr;
    bool eggs_too = true;
    if (argc > 2 && std::string(argv[1]) == "--chains") {
        chains_path = argv[2];
        argc -= 2;
        argv += 2;
        if (argc > 1 && std::string(argv[1]) == "--chains-only") {
            eggs_too = false;
            argc -= 1;
            argv += 1;
        }
    }
    if (argc < 6 || (argc - 3) % 3 != 0) {
        std::fprintf(stderr, "usage: egg-svg [--chains CONTACTS [--chains-only]] DUMP OUT.svg a1 b1 K1 [a2 b2 K2 ...]  (one shape per atom type)\n");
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
    // the styles once, by class: a picture of thousands of eggs stays small
    std::fprintf(out, "<style>polygon{stroke:black;stroke-width:0.6;fill-opacity:%s}line{stroke:#8b1a1a;"
                      "stroke-linecap:round}", chains_path ? "0.35" : "1");
    for (int t = 0; t < 6; t++) std::fprintf(out, ".t%d{fill:%s}", t, fills[t]);
    std::fprintf(out, "</style>\n");
    std::fprintf(out, "<rect x=\"10\" y=\"10\" width=\"%.2f\" height=\"%.2f\" fill=\"white\" stroke=\"black\" stroke-width=\"3\"/>\n",
                 w * scale, h * scale);
    int skipped = 0;
    for (const Atom &a : frame.atoms) {
        if (!eggs_too) break;
        if (a.type < 1 || a.type > static_cast<int>(shapes.size())) {
            skipped++;
            continue;
        }
        const egg_shape &s = shapes[a.type - 1];
        const double c = std::cos(a.theta), sn = std::sin(a.theta);
        std::fprintf(out, "<polygon class=\"t%d\" points=\"", (a.type - 1) % 6);
        const int n = 32;  // (a tenth of a pixel: fine for an 800-pixel picture)
        for (int k = 0; k < n; k++) {
            // the boundary point at parameter t, about the mass centre
            const double t = 2.0 * M_PI * k / n;
            const double lx = s.a * std::cos(t) - s.xc;
            const double ly = s.b * std::sin(t) / std::sqrt(1.0 + s.K * std::cos(t));
            const double gx = a.x + c * lx - sn * ly, gy = a.y + sn * lx + c * ly;
            std::fprintf(out, "%.1f,%.1f ", 10 + (gx - frame.lo[0]) * scale, 10 + (frame.hi[1] - gy) * scale);
        }
        std::fprintf(out, "\"/>\n");
    }
    std::vector<Chain> chains;
    if (chains_path) {
        if (!read_last_chains(chains_path, chains)) {
            std::fprintf(stderr, "egg-svg: %s holds no frame of a dump local\n", chains_path);
            return 1;
        }
        std::map<int, const Atom *> by_id;
        for (const Atom &a : frame.atoms) by_id[a.id] = &a;
        double largest = 0.0;
        for (const Chain &c : chains) largest = std::max(largest, c.fn);
        for (const Chain &c : chains) {
            const auto i = by_id.find(c.i), j = by_id.find(c.j);
            if (i == by_id.end() || j == by_id.end() || !(c.fn > 0.0)) continue;
            const double dx = j->second->x - i->second->x, dy = j->second->y - i->second->y;
            if (std::fabs(dx) > 0.5 * w || std::fabs(dy) > 0.5 * h) continue;  // across a periodic side
            std::fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke-width=\"%.2f\"/>\n",
                         10 + (i->second->x - frame.lo[0]) * scale, 10 + (frame.hi[1] - i->second->y) * scale,
                         10 + (j->second->x - frame.lo[0]) * scale, 10 + (frame.hi[1] - j->second->y) * scale,
                         0.3 + 6.0 * c.fn / largest);
        }
    }
    std::fprintf(out, "</svg>\n");
    std::fclose(out);
    std::printf("egg-svg: %zu eggs drawn in %s", eggs_too ? frame.atoms.size() - skipped : 0, argv[2]);
    if (chains_path) std::printf(", %zu force chains (width: normal force)", chains.size());
    if (skipped) std::printf(" (%d of a type without a shape left out)", skipped);
    std::printf("\n");
    return 0;
}
