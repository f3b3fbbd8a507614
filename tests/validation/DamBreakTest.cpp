// Dam break against Martin & Moyce (1952), Table 2 (tests/data/damBreak_MartinMoyce1952_n2.csv).
// Metric: relative RMS of Z = x_front / a over 0.84 <= T <= 3.0; tolerance (from the data
// file): <= 5 % with the best global time shift |dT| <= 0.3, <= 10 % with no shift.
// Reduced resolution for CI: a / dx = 25.

#include "io/Case.h"
#include "io/MartinMoyce.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>

using namespace tfsph;

namespace {

FrontScore runDamBreak(const std::string& kernel, int perA) {
    const double a = 0.05715, g = 9.81;
    auto dir = test::copyTutorial("damBreak2D", "damBreak_" + kernel + std::to_string(perA));
    test::setKey(dir, "constant/geometry", "particleSpacing", std::to_string(a / perA));
    test::setKey(dir, "system/sphSchemes", "kernel.type", kernel);
    Case c(dir);
    Scene<2> s(c);
    std::vector<double> t{0.0}, xf;
    auto front = [&] {
        double m = 0;
        for (const auto& x : s.phase().position()) m = std::max(m, x[0]);
        return m + 0.5 * s.dx();
    };
    xf.push_back(front());
    const double tEnd = 3.2 / std::sqrt(2 * g / a), sample = 0.002;
    double time = 0.0;
    while (time < tEnd) {
        double next = t.back() + sample;
        while (time < next - 1e-12) time += s.advance(next - time);
        t.push_back(time);
        xf.push_back(front());
    }
    auto score = scoreFront(nondimensionalFront(t, xf, a, g),
                            readMartinMoyce(test::dataFile("damBreak_MartinMoyce1952_n2.csv")));
    std::printf(
        "dam break %s a/dx=%d: RMS %.2f %% (no shift), %.2f %% (shift dT = %.3f), %d points\n",
        kernel.c_str(), perA, 100 * score.rmsNoShift, 100 * score.rmsShifted, score.shift,
        score.points);
    return score;
}

TEST(DamBreakMartinMoyce, SurgeFrontWendlandC2) {
    auto s = runDamBreak("WendlandC2", 25);
    EXPECT_EQ(s.points, 12);
    EXPECT_LE(s.rmsShifted, 0.05);
    EXPECT_LE(s.rmsNoShift, 0.10);
}

TEST(DamBreakMartinMoyce, SurgeFrontCubicSpline) {
    auto s = runDamBreak("CubicSpline", 25);
    EXPECT_LE(s.rmsShifted, 0.05);
    EXPECT_LE(s.rmsNoShift, 0.10);
}

} // namespace
