// Poiseuille start-up flow against the series solution of Morris, Fox & Zhu (1997)
// (tests/data/poiseuille_Morris1997.md). Metric: L2 norm over the channel of the
// velocity profile error, relative to v0 = F L^2 / (8 nu). Tolerance: <= 2 % at each tabulated
// time of the transient, <= 1 % at steady state (t = 1 s), with 20 particles across L; the
// error falls from 20 to 40 particles across.

#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <map>

using namespace tfsph;

namespace {

constexpr double L = 1e-3, nu = 1e-6, F = 2e-4, v0 = F * L * L / (8 * nu);

double series(double y, double t) {
    double v = F / (2 * nu) * y * (L - y);
    for (int n = 0; n < 200; ++n) {
        const double k = 2 * n + 1;
        v -= 4 * F * L * L / (nu * std::pow(M_PI, 3) * k * k * k) * std::sin(M_PI * y * k / L) *
             std::exp(-k * k * M_PI * M_PI * nu * t / (L * L));
    }
    return v;
}

TEST(Poiseuille, SeriesSolutionReproducesTabulatedValues) {
    EXPECT_NEAR(series(L / 2, 0.0225), 4.4655e-6, 1e-9);
    EXPECT_NEAR(series(L / 4, 0.225), 1.6770e-5, 1e-9);
    EXPECT_NEAR(series(L / 2, 1.0), 2.4999e-5, 1e-9);
}

std::vector<double> profileErrors(int across, const std::vector<double>& times) {
    auto dir = test::copyTutorial("poiseuille2D", "poiseuille" + std::to_string(across));
    const double dx = L / across;
    test::setKey(dir, "constant/geometry", "particleSpacing", fmt::format("{:.10g}", dx));
    test::setKey(dir, "constant/geometry", "walls[0].min", fmt::format("[0, {:.10g}]", -3 * dx));
    test::setKey(dir, "constant/geometry", "walls[1].max",
                 fmt::format("[5.0e-4, {:.10g}]", L + 3 * dx));
    Case c(dir);
    Scene<2> s(c);
    std::vector<double> errors;
    double time = 0.0;
    for (double target : times) {
        while (time < target - 1e-12) time += s.advance(target - time);
        std::map<long, std::pair<double, int>> layers;
        const auto& x = s.phase().position();
        const auto& v = s.phase().vector("velocity");
        for (std::size_t i = 0; i < x.size(); ++i) {
            auto& l = layers[std::lround(x[i][1] / dx - 0.5)];
            l.first += v[i][0];
            l.second += 1;
        }
        double sum = 0;
        for (const auto& [k, l] : layers) {
            const double y = (k + 0.5) * dx;
            sum += std::pow(l.first / l.second - series(y, time), 2);
            if (std::getenv("TFSPH_TEST_VERBOSE"))
                std::printf("  y/L %.4f  v/v0 %.5f  exact %.5f\n", y / L, l.first / l.second / v0,
                            series(y, time) / v0);
        }
        errors.push_back(std::sqrt(sum / layers.size()) / v0);
        std::printf("poiseuille %d across: t = %.4f s, L2 error %.3f %% of v0\n", across, time,
                    100 * errors.back());
    }
    return errors;
}

TEST(Poiseuille, StartUpProfileMatchesMorris1997) {
    const std::vector<double> times = {0.0225, 0.045, 0.1125, 0.225, 0.5, 1.0};
    auto e20 = profileErrors(20, times);
    for (std::size_t k = 0; k < times.size(); ++k) EXPECT_LE(e20[k], 0.02) << "t = " << times[k];
    EXPECT_LE(e20.back(), 0.01) << "steady state";
    auto e40 = profileErrors(40, {0.225, 1.0});
    EXPECT_LT(e40[0], e20[3]) << "error must fall with resolution (transient)";
    EXPECT_LT(e40[1], e20[5]) << "error must fall with resolution (steady)";
}

} // namespace
