// Particle shifting (seed paper Eqs. 25-26, Fig. 13).
// 1. The models' displacements from given neighbour sums: Xu et al. (2009) pushes a particle
//    away from a close neighbour by chi r0^2 v_max dt / m_T sum m_j r_ij / r^3; Lind et al.
//    (2012) moves it down the concentration gradient, only along the surface where the kernel is
//    cut short, and at most its cap.
// 2. The stability test of Fig. 13: a submerged jet (test::submergedJet) opens voids below its
//    nozzle without shifting. Reference: the water's own filling of the window below the
//    nozzle. Metric: the fraction of cells 2 dx wide in that window without a water particle.
//    Tolerance: with shifting at most a stated bound and below the run without.

#include "io/Case.h"
#include "models/shifting/LindShifting.h"
#include "models/shifting/XuShifting.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <iostream>
#include <vector>

using namespace tfsph;

namespace {

/// The fraction of the cells (2 dx wide) of the window below the nozzle that hold no water.
double emptyFraction(const ParticleSet<2>& water, double x0, double x1, double y0, double y1,
                     double cell) {
    const int nx = static_cast<int>(std::lround((x1 - x0) / cell));
    const int ny = static_cast<int>(std::lround((y1 - y0) / cell));
    std::vector<char> filled(static_cast<std::size_t>(nx * ny), 0);
    for (const auto& x : water.position()) {
        const int i = static_cast<int>(std::floor((x[0] - x0) / cell));
        const int j = static_cast<int>(std::floor((x[1] - y0) / cell));
        if (i >= 0 && i < nx && j >= 0 && j < ny) filled[static_cast<std::size_t>(j * nx + i)] = 1;
    }
    int empty = 0;
    for (char f : filled) empty += f == 0;
    return static_cast<double>(empty) / static_cast<double>(filled.size());
}

double voidsBelowTheNozzle(const std::string& shifting, double speed, double until) {
    Case c(test::submergedJet("shifting_" + std::to_string(shifting.size()), speed, shifting));
    Scene<2> s(c);
    double worst = 0.0;
    while (s.time() < until) {
        s.advance(1e-3);
        worst = std::max(worst, emptyFraction(s.phase(), 0.12, 0.18, 0.12, 0.2, 0.005));
    }
    std::cout << shifting << ": largest empty fraction " << worst << " until t = " << s.time()
              << "\n";
    return worst;
}

} // namespace

TEST(Shifting, KeepsTheVoidsBelowASubmergedJetClosed) {
    // V_j = 2 m/s to t = 0.05 s, the window 0.06 m wide and 0.08 m deep below the exit. Without
    // shifting 15 % of its cells empty; Lind's shifting keeps it full (bound 2 %); Xu's, at
    // chi = 0.1, halves the voids (at the paper's chi = 0.01 it removes a twentieth of them).
    const double without = voidsBelowTheNozzle("{type: none}", 2.0, 0.05);
    EXPECT_GT(without, 0.10) << "without shifting the jet must open voids";
    EXPECT_LT(voidsBelowTheNozzle("{type: Lind}", 2.0, 0.05), 0.02);
    EXPECT_LT(voidsBelowTheNozzle("{type: Xu, chi: 0.1}", 2.0, 0.05), 0.7 * without);
}

TEST(Shifting, XuPushesAParticleAwayFromItsCloseNeighbour) {
    // Two neighbours of 1 kg along x, at r = 0.5 and 1 (r_ij = x_i - x_j = +0.5, -1): sum
    // m r / r^3 = 1 / 0.25 - 1 = 3 along x; r0 = 0.75, m_T = 2; chi 0.1, v_max 2, dt 0.01.
    ShiftingSums s;
    s.inverseSquare = {3.0, 0.0, 0.0};
    s.distance = 1.5;
    s.count = 2;
    s.mass = 2.0;
    const XuShifting xu(Dictionary::fromString("{chi: 0.1}", "test"));
    double out[2] = {0, 0};
    const double speed = 2.0;
    xu.displacements(&s, &speed, 1, ShiftingContext{0.1, 0.05, 0.01, 2.0, 2}, out);
    EXPECT_NEAR(out[0], 0.1 / 2.0 * 0.75 * 0.75 * 2.0 * 0.01 * 3.0, 1e-15);
    EXPECT_EQ(out[1], 0.0);
}

TEST(Shifting, LindMovesDownTheConcentrationGradientAndAlongTheSurfaceOnly) {
    const LindShifting lind(
        Dictionary::fromString("{A: 2, surfaceConcentration: 0.75, maxDisplacement: 0.2}", "test"));
    const ShiftingContext c{0.01, 0.0067, 1e-4, 1.0, 2};
    const double speed = 1.0;
    ShiftingSums inside;
    inside.gradC = {10.0, -20.0, 0.0};
    inside.concentration = 1.0;
    double out[2] = {0, 0};
    lind.displacements(&inside, &speed, 1, c, out);
    const double d = 2.0 * 0.01 * 1.0 * 1e-4; // D = A h |v| dt
    EXPECT_NEAR(out[0], -d * 10.0, 1e-18);
    EXPECT_NEAR(out[1], d * 20.0, 1e-18);
    // At the surface (C < 0.75) the gradient is its normal: a displacement along it is removed.
    ShiftingSums surface = inside;
    surface.concentration = 0.5;
    surface.gradC = {0.0, -30.0, 0.0};
    lind.displacements(&surface, &speed, 1, c, out);
    EXPECT_NEAR(out[0], 0.0, 1e-18);
    EXPECT_NEAR(out[1], 0.0, 1e-18);
    // The cap: at most 0.2 h.
    ShiftingSums steep = inside;
    steep.gradC = {1e6, 0.0, 0.0};
    lind.displacements(&steep, &speed, 1, c, out);
    EXPECT_NEAR(out[0], -0.2 * 0.01, 1e-15);
}
