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

template <int D>
void checkHydrostatic(const std::string& caseDir, double H, double width, long steps) {
    Case c(caseDir);
    Scene<D> s(c);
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

TEST(HydrostaticTank, Pressure2DMatchesRhoGH) {
    auto dir = test::copyTutorial("hydrostaticTank2D", "hydrostatic2D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0125");
    checkHydrostatic<2>(dir, 0.5, 0.5, 10000);
}

TEST(HydrostaticTank, Pressure3DMatchesRhoGH) {
    auto dir = test::scratchDir("hydrostatic3D");
    test::writeFile(dir, "system/controlDict", "endTime: 1\nwriteInterval: 0.1\n");
    test::writeFile(dir, "system/sphSchemes",
                    "phases: {water: {artificialViscosity: {type: Monaghan, alpha: 0.1}}}\n");
    test::writeFile(dir, "constant/phaseProperties",
                    "gravity: [0, 0, -9.81]\n"
                    "phases: {water: {material: weaklyCompressible, rho0: 1000, c0: 15}}\n");
    test::writeFile(dir, "constant/geometry",
                    "dimension: 3\nparticleSpacing: 0.025\n"
                    "domain: {min: [-0.1, -0.1, -0.1], max: [0.3, 0.3, 0.4]}\n"
                    "blocks:\n  - {name: pool, phase: water, shape: box, min: [0, 0, 0], max: "
                    "[0.2, 0.2, 0.2]}\n"
                    "walls:\n  - {name: walls, shape: tank, min: [0, 0, 0], max: [0.2, 0.2, 0.3], "
                    "open: [zMax]}\n");
    test::writeFile(dir, "constant/boundaryConditions", "walls: {type: dynamic}\n");
    checkHydrostatic<3>(dir, 0.2, 0.2, 3000);
}

} // namespace
