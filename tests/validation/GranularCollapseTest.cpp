// Dry granular column collapse, Bui et al. (2008) aluminium bars (tests/data/
// granularCollapse_Bui2008.md): L0 = 0.2 m, H0 = 0.1 m against the left wall of a 1 m tank, the
// tutorial's material and schemes at its dx = 2.5 mm = H0/40 (the coarsest spacing that resolves
// the 5 mm toe), run to t = 1 s.
// Reference: the experiment's final free surface (tests/data/granularCollapse_Bui2008_surface.csv,
// 23 points): 10 mm thick at x = 0.368 m, 5 mm at 0.396 m.
// Metric (as tutorials/common/granularDeposit.py): the thickness in columns 2 dx wide from the
// wall (highest particle + dx/2); a toe is where it first falls below 10 mm or 5 mm, interpolated
// between column centres; the RMS of the thickness against the experiment at its points.
// Tolerance: the 10 mm toe within 5 % of 0.368 m, the 5 mm toe within 10 % of 0.396 m, the RMS at
// most 5 mm; height at the wall within 5 % of H0; at rest (max |v| < 1e-3 m/s) at t = 1 s; mass and
// particle count unchanged; no particle near the tank's end wall.

#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <fstream>
#include <sstream>

using namespace tfsph;

namespace {

struct Deposit {
    double toe10, toe5, rms, farthest, heightAtWall, vmax, mass0, mass;
    std::size_t particles0, particles;
};

/// The experiment's surface: x [m], thickness [m].
std::vector<std::array<double, 2>> experiment() {
    std::ifstream in(test::dataFile("granularCollapse_Bui2008_surface.csv"));
    std::vector<std::array<double, 2>> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
        std::istringstream s(line);
        std::array<double, 2> p{};
        char comma;
        s >> p[0] >> comma >> p[1];
        out.push_back(p);
    }
    return out;
}

/// Where the column thicknesses `top` (centres (k + 1/2) w) first fall below h.
double toeAt(const std::vector<double>& top, double w, double h) {
    std::size_t b = 0;
    while (b < top.size() && top[b] >= h) ++b;
    if (b == 0 || b == top.size()) return b == 0 ? 0.0 : top.size() * w;
    return (b - 0.5) * w + (top[b - 1] - h) / (top[b - 1] - top[b]) * w;
}

/// The thickness interpolated between column centres at x (the first column's before its centre,
/// 0 beyond the last column).
double thicknessAt(const std::vector<double>& top, double w, double x) {
    const double k = x / w - 0.5;
    if (k <= 0) return top.front();
    const auto b = static_cast<std::size_t>(k);
    if (b + 1 >= top.size()) return 0.0;
    return top[b] + (k - b) * (top[b + 1] - top[b]);
}

const Deposit& deposit() {
    static const Deposit d = [] {
        auto dir = test::copyTutorial("granularCollapse2D", "granularCollapse");
        test::setKey(dir, "constant/geometry", "particleSpacing", "0.0025");
        Case c(dir);
        Scene<2> s(c);
        Deposit out{};
        const double dx = s.dx(), w = 2 * dx;
        out.particles0 = s.phase().size();
        for (double m : s.phase().scalar("mass")) out.mass0 += m;
        double t = 0;
        while (t < 1.0) t += s.advance(1.0 - t);
        const auto& x = s.phase().position();
        out.particles = x.size();
        for (double m : s.phase().scalar("mass")) out.mass += m;
        std::vector<double> top;
        for (std::size_t i = 0; i < x.size(); ++i) {
            out.farthest = std::max(out.farthest, x[i][0] + 0.5 * dx);
            if (x[i][0] < dx) out.heightAtWall = std::max(out.heightAtWall, x[i][1] + 0.5 * dx);
            out.vmax = std::max(out.vmax, s.phase().vector("velocity")[i].norm());
            const auto b = static_cast<std::size_t>(std::max(0.0, x[i][0]) / w);
            if (b + 2 > top.size()) top.resize(b + 2, 0.0);
            top[b] = std::max(top[b], x[i][1] + 0.5 * dx);
        }
        out.toe10 = toeAt(top, w, 0.010);
        out.toe5 = toeAt(top, w, 0.005);
        double sum = 0;
        const auto points = experiment();
        for (const auto& p : points) sum += std::pow(thicknessAt(top, w, p[0]) - p[1], 2);
        out.rms = std::sqrt(sum / points.size());
        std::printf("granular collapse: toes %.4f m (10 mm), %.4f m (5 mm), surface RMS %.2f mm, "
                    "farthest %.4f m, height at wall %.4f m, max |v| %.3g m/s\n",
                    out.toe10, out.toe5, 1e3 * out.rms, out.farthest, out.heightAtWall, out.vmax);
        return out;
    }();
    return d;
}

TEST(GranularCollapse, ReferenceSurfaceHasItsTwentyThreePoints) {
    EXPECT_EQ(experiment().size(), 23u);
}

// One CTest entry (a process of its own) for every check, so that the collapse runs once.
TEST(GranularCollapse, DepositAgainstBui2008) {
    const auto& d = deposit();
    EXPECT_NEAR(d.toe10, 0.368, 0.05 * 0.368) << "10 mm toe";
    EXPECT_NEAR(d.toe5, 0.396, 0.10 * 0.396) << "5 mm toe";
    EXPECT_LE(d.rms, 0.005) << "surface RMS against the experiment";
    EXPECT_NEAR(d.heightAtWall, 0.1, 0.005);
    EXPECT_LT(d.vmax, 1e-3) << "not at rest at t = 1 s";
    EXPECT_EQ(d.particles, d.particles0);
    EXPECT_DOUBLE_EQ(d.mass, d.mass0);
    EXPECT_LT(d.farthest, 0.95) << "the soil reached the tank's end wall";
}

} // namespace
