// Geostatic column of linear elastic soil, laterally confined (periodic sides) on a free-slip
// floor, settled from zero stress under gravity with velocity damping.
// Reference: sigma_yy = -rho0 g (H - y) and sigma_xx / sigma_yy = K0 = nu / (1 - nu) (plane
// strain, and in 3D both lateral stresses). Metric after 0.5 s: max |sigma_yy - ref| <= 2 % of
// rho0 g H over every particle; the mean ratio of the lateral to the vertical stress below the
// top two rows within 5 % of K0; residual speed < 1e-4 m/s.

#include "io/Case.h"
#include "solvers/SoilSolver.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>

using namespace tfsph;

namespace {

constexpr double kRho = 2000.0, kG = 9.81, kH = 0.5, kNu = 0.3;

std::string geostaticCase(int D) {
    const std::string dir = test::scratchDir(fmt::format("geostatic{}D", D));
    // Periodic sides at least 3 kernel supports wide; in 3D 4 supports, so that a particle's
    // 27 cells are not the whole domain.
    const double dx = D == 2 ? 0.025 : 0.05, width = D == 2 ? 0.25 : 0.6;
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 0.5\nwriteInterval: 0.5\n");
    test::writeFile(dir, "system/sphSchemes",
                    "soil:\n  artificialViscosity: {type: Monaghan, alpha: 0.1}\n");
    test::writeFile(dir, "constant/phaseProperties",
                    fmt::format("gravity: [0, -9.81{}]\nsoil:\n  rho0: {}\n  dampingCoefficient: "
                                "50\n  law: {{type: linearElastic, E: 1.0e7, nu: {}}}\n",
                                D == 3 ? ", 0" : "", kRho, kNu));
    auto at = [&](double y, double w) {
        return D == 2 ? fmt::format("[{}, {}]", w, y) : fmt::format("[{}, {}, {}]", w, y, w);
    };
    test::writeFile(
        dir, "constant/geometry",
        fmt::format("dimension: {}\nparticleSpacing: {}\ndomain: {{min: {}, max: {}}}\n"
                    "blocks:\n  - {{name: column, phase: soil, shape: box, min: {}, max: {}}}\n"
                    "walls:\n  - {{name: floor, shape: box, min: {}, max: {}}}\n",
                    D, dx, at(-0.2, 0), at(kH + 0.1, width), at(0, 0), at(kH, width), at(-0.2, 0),
                    at(0, width)));
    test::writeFile(dir, "constant/boundaryConditions",
                    fmt::format("periodic: [x{}]\nfloor: {{type: dynamic, noSlip: false}}\n",
                                D == 3 ? ", z" : ""));
    return dir;
}

template <int D> void checkGeostatic() {
    Case c(geostaticCase(D));
    SoilSolver<D> s(c);
    double t = 0;
    while (t < 0.5) t += s.advance(0.5 - t);
    const auto& soil = s.soil();
    const auto& x = soil.position();
    const double K0 = kNu / (1 - kNu), scale = kRho * kG * kH;
    double maxError = 0, ratio = 0, vmax = 0;
    int n = 0;
    for (std::size_t i = 0; i < soil.size(); ++i) {
        const Tensor3 sigma = SoilSolver<D>::stress(soil, i);
        const double y = x[i][1];
        maxError = std::max(maxError, std::abs(sigma(1, 1) + kRho * kG * (kH - y)));
        vmax = std::max(vmax, soil.vector("velocity")[i].norm());
        if (y > kH - 2 * s.dx()) continue;
        ratio += sigma(0, 0) / sigma(1, 1) + (D == 3 ? sigma(2, 2) / sigma(1, 1) : 0.0);
        n += D == 3 ? 2 : 1;
    }
    ratio /= n;
    std::printf("%dD: max |sigma_yy error| %.3f %% of rho g H, lateral/vertical %.4f (K0 %.4f)\n",
                D, 100 * maxError / scale, ratio, K0);
    EXPECT_LE(maxError, 0.02 * scale);
    EXPECT_NEAR(ratio, K0, 0.05 * K0);
    EXPECT_LT(vmax, 1e-4);
}

TEST(Geostatic, ElasticColumn2D) {
    checkGeostatic<2>();
}
TEST(Geostatic, ElasticColumn3D) {
    checkGeostatic<3>();
}

} // namespace
