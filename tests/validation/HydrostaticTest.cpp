// Hydrostatic tank (reference: p = rho g (H - y), tests/data/hydrostatic.md).
// Metric: after 1e4 steps, pressure of the fluid farther than one kernel support (2h) from the
// walls and one h below the surface, against rho g (H - y): at the last step L2 <= 1 % and
// max <= 3 % of rho g H; layer means averaged over the last 20 % of the steps (the remaining
// acoustic oscillation averages out) within 2 % of rho g (H - y) where that is >= 10 % of rho g H;
// residual speed < 1 % of sqrt(g H); free-surface drift < 0.5 dx between step 5000 and step 10000.

#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <limits>
#include <map>

using namespace tfsph;

namespace {

template <int D> double surfaceHeight(const Scene<D>& s) {
    double top = -1e30;
    for (const auto& x : s.phase().position()) top = std::max(top, x[D - 1]);
    return top;
}

template <int D> void checkHydrostatic(Scene<D>& s, double H, double width, long steps) {
    const double dx = s.dx(), h = s.h(), g = 9.81, rho0 = 1000.0;
    double surfaceMid = 0;
    std::map<long, std::pair<double, int>> layers;
    auto interior = [&](const Vec<D>& x) {
        bool in = x[D - 1] < H - h && x[D - 1] > 2 * h;
        for (int d = 0; d < D - 1; ++d) in = in && x[d] > 2 * h && x[d] < width - 2 * h;
        return in;
    };
    for (long k = 0; k < steps; ++k) {
        s.advance(std::numeric_limits<double>::infinity());
        if (k == steps / 2) surfaceMid = surfaceHeight(s);
        if (k < steps * 4 / 5) continue;
        const auto& x = s.phase().position();
        const auto& p = s.phase().scalar("pressure");
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (!interior(x[i])) continue;
            auto& l = layers[std::lround(x[i][D - 1] / dx - 0.5)];
            l.first += p[i];
            l.second += 1;
        }
    }
    const double drift = std::abs(surfaceHeight(s) - surfaceMid);
    if (std::getenv("TFSPH_TEST_VERBOSE"))
        std::printf("surface top particle %.5f (H - dx/2 = %.5f)\n", surfaceHeight(s),
                    H - 0.5 * dx);
    EXPECT_LT(drift, 0.5 * dx) << "free surface drift";

    const auto& x = s.phase().position();
    const auto& v = s.phase().vector("velocity");
    const auto& p = s.phase().scalar("pressure");
    double vmax = 0, sum2 = 0, emax = 0;
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        vmax = std::max(vmax, v[i].norm());
        if (!interior(x[i])) continue;
        const double exact = rho0 * g * (H - x[i][D - 1]);
        const double e = (p[i] - exact) / (rho0 * g * H);
        sum2 += e * e;
        emax = std::max(emax, std::abs(e));
        ++n;
    }
    ASSERT_GT(n, 10);
    const double l2 = std::sqrt(sum2 / n);
    std::printf("hydrostatic %dD: pressure L2 %.3f %%, max %.3f %% of rho g H; max speed %.3g m/s "
                "(%.3f %% of sqrt(gH)); surface drift %.3g dx\n",
                D, 100 * l2, 100 * emax, vmax, 100 * vmax / std::sqrt(g * H), drift / dx);
    EXPECT_LT(l2, 0.01);
    EXPECT_LT(emax, 0.03);
    EXPECT_LT(vmax, 0.01 * std::sqrt(g * H));
    for (const auto& [k, l] : layers) {
        const double y = (k + 0.5) * dx, exact = rho0 * g * (H - y);
        if (std::getenv("TFSPH_TEST_VERBOSE"))
            std::printf("  layer %ld y %.4f p %.2f exact %.2f err %.3f %%\n", k, y,
                        l.first / l.second, exact, 100 * (l.first / l.second - exact) / exact);
        if (exact < 0.1 * rho0 * g * H || y < 2 * h) continue;
        EXPECT_NEAR(l.first / l.second, exact, 0.02 * exact) << "layer y = " << y;
    }
}

template <int D>
void checkHydrostatic(const std::string& caseDir, double H, double width, long steps) {
    Case c(caseDir);
    Scene<D> s(c);
    checkHydrostatic(s, H, width, steps);
}

TEST(HydrostaticTank, Pressure2DMatchesRhoGH) {
    auto dir = test::copyTutorial("hydrostaticTank2D", "hydrostatic2D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0125");
    checkHydrostatic<2>(dir, 0.5, 0.5, 10000);
}

/// The least-squares line p = a + b y through the pressures of the water particles in the
/// lower half of the tank, more than a support (2h) from its walls, at the current step.
std::pair<double, double> pressureLine(const Scene<2>& s, double H) {
    const auto& x = s.phase().position();
    const auto& p = s.phase().scalar("pressure");
    double n = 0, sy = 0, sp = 0, syy = 0, syp = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i][1] < 2 * s.h() || x[i][1] > 0.5 * H) continue;
        if (x[i][0] < 2 * s.h() || x[i][0] > H - 2 * s.h()) continue;
        n += 1, sy += x[i][1], sp += p[i], syy += x[i][1] * x[i][1], syp += x[i][1] * p[i];
    }
    const double b = (n * syp - sy * sp) / (n * syy - sy * sy);
    return {(sp - b * sy) / n, b};
}

// Walls of Adami, Hu & Adams (2012): the wall particles' pressure is extrapolated from the
// water, p_w = (sum p_f W + g . sum rho_f r_wf W) / sum W, so the floor's rows carry the
// pressure of the water's own hydrostatic line continued to their depth. Metric (besides the
// tank's): at the last step, the floor's wall particles within a kernel support of the water's
// bottom row (the deeper ones see no water and keep the reference density) and at least a
// support from the side walls, against the least-squares line of the water's pressure in the
// lower half of the tank, continued to y_w. Tolerance 1 % of rho g H (measured 0.71 %; a
// dynamic wall's rows, which carry what their continuity gave them, are 2.8 % off).
TEST(HydrostaticTank, AdamiWallsCarryTheExtrapolatedPressure) {
    auto dir = test::copyTutorial("hydrostaticTank2D", "hydrostaticAdami2D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0125");
    test::writeFile(dir, "constant/boundaryConditions", "walls: {type: adami}\n");
    Case c(dir);
    Scene<2> s(c);
    constexpr double H = 0.5, g = 9.81, rho0 = 1000.0;
    checkHydrostatic(s, H, 0.5, 10000);
    const auto [a, b] = pressureLine(s, H);
    const auto& wall = s.walls()[0];
    double emax = 0;
    int n = 0;
    for (std::size_t i = 0; i < wall.size(); ++i) {
        const auto& x = wall.position()[i];
        if (x[1] > 0 || x[0] < 2 * s.h() || x[0] > H - 2 * s.h()) continue;
        if (0.5 * s.dx() - x[1] >= 2 * s.h()) continue; // the support of the default kernel
        const double line = a + b * x[1];
        emax = std::max(emax, std::abs(wall.scalar("pressure")[i] - line) / (rho0 * g * H));
        if (std::getenv("TFSPH_TEST_VERBOSE"))
            std::printf("  wall (%.4f, %.4f) p %.2f line %.2f\n", x[0], x[1],
                        wall.scalar("pressure")[i], line);
        ++n;
    }
    std::printf("adami floor: %d wall particles, the water's line dp/dy = %.1f Pa/m (-rho0 g = "
                "%.1f); largest error %.3f %% of rho g H\n",
                n, b, -rho0 * g, 100 * emax);
    ASSERT_GT(n, 10);
    EXPECT_LT(emax, 0.01);
}

} // namespace
