// Geostatic column of linear elastic soil, laterally confined (periodic sides) on a free-slip
// floor, settled from zero stress under gravity with velocity damping.
// Reference: sigma_yy = -rho0 g (H - y) and sigma_xx / sigma_yy = K0 = nu / (1 - nu) (plane
// strain, and in 3D both lateral stresses). Metric after 0.5 s: max |sigma_yy - ref| <= 2 % of
// rho0 g H over every particle; the mean ratio of the lateral to the vertical stress below the
// top two rows within 5 % of K0; residual speed < 1e-4 m/s.
// The geostatic start (geometry block key geostatic: {K0}) of a Drucker-Prager column: the same
// reference holds at t = 0 to round-off with the lateral ratio K0 given, and the column stays
// in equilibrium without damping: after 0.2 s max |v| is below a tenth of that of the same
// column started from zero stress, and sigma_yy is still within 2 % of rho0 g H.

#include "io/Case.h"
#include "solvers/Scene.h"
#include "solvers/materials/ElastoPlastic.h"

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
                    "phases:\n  soil:\n    artificialViscosity: {type: Monaghan, alpha: 0.1}\n");
    test::writeFile(
        dir, "constant/phaseProperties",
        fmt::format("gravity: [0, -9.81{}]\nphases:\n  soil:\n    material: elastoPlastic\n"
                    "    rho0: {}\n    dampingCoefficient: 50\n"
                    "    law: {{type: linearElastic, E: 1.0e7, nu: {}}}\n",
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
    Scene<D> s(c);
    double t = 0;
    while (t < 0.5) t += s.advance(0.5 - t);
    const auto& soil = s.phase();
    const auto& x = soil.position();
    const double K0 = kNu / (1 - kNu), scale = kRho * kG * kH;
    double maxError = 0, ratio = 0, vmax = 0;
    int n = 0;
    for (std::size_t i = 0; i < soil.size(); ++i) {
        const Tensor3 sigma = soilStress<D>(soil, i);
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

/// A Drucker-Prager column (theta 30 deg) on a free-slip floor with periodic sides, undamped,
/// started from zero stress or from the geostatic state with lateral ratio K0 (`geostatic`).
std::string drySandColumn(const std::string& name, const std::string& geostatic) {
    const std::string dir = test::scratchDir(name);
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 0.2\nwriteInterval: 0.2\n");
    test::writeFile(dir, "system/sphSchemes",
                    "phases:\n  soil:\n    artificialViscosity: {type: Monaghan, alpha: 0.1}\n");
    test::writeFile(
        dir, "constant/phaseProperties",
        fmt::format("gravity: [0, -9.81]\nphases:\n  soil:\n    material: elastoPlastic\n"
                    "    rho0: {}\n    law: {{type: "
                    "DruckerPragerNonAssociated, E: 1.0e7, nu: {}, frictionAngle: 30, "
                    "cohesion: 0, dilatancyAngle: 0}}\n",
                    kRho, kNu));
    test::writeFile(dir, "constant/geometry",
                    fmt::format("dimension: 2\nparticleSpacing: 0.025\ndomain: {{min: [0, -0.2], "
                                "max: [0.25, 0.6]}}\nblocks:\n  - {{name: column, phase: soil, "
                                "shape: box, min: [0, 0], max: [0.25, {}]{}}}\nwalls:\n  - {{name: "
                                "floor, shape: box, min: [0, -0.2], max: [0.25, 0]}}\n",
                                kH, geostatic));
    test::writeFile(dir, "constant/boundaryConditions",
                    "periodic: [x]\nfloor: {type: dynamic, noSlip: false}\n");
    return dir;
}

double largestSpeed(const Scene<2>& s) {
    double vmax = 0;
    for (const auto& v : s.phase().vector("velocity")) vmax = std::max(vmax, v.norm());
    return vmax;
}

/// Largest |sigma_yy + rho0 g (H - y)| and |sigma_xx - K0 sigma_yy| over the column.
std::pair<double, double> geostaticErrors(const Scene<2>& s, double K0) {
    double vertical = 0, lateral = 0;
    const auto& x = s.phase().position();
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Tensor3 sigma = soilStress<2>(s.phase(), i);
        vertical = std::max(vertical, std::abs(sigma(1, 1) + kRho * kG * (kH - x[i][1])));
        lateral = std::max(lateral, std::abs(sigma(0, 0) - K0 * sigma(1, 1)) +
                                        std::abs(sigma(2, 2) - K0 * sigma(1, 1)));
    }
    return {vertical, lateral};
}

TEST(Geostatic, GeostaticStartIsInEquilibrium) {
    constexpr double K0 = 0.5, scale = kRho * kG * kH; // Jaky: 1 - sin 30 deg
    Case geostatic(drySandColumn("geostaticStart", ", geostatic: {K0: 0.5}"));
    Scene<2> s(geostatic);
    const auto [vertical0, lateral0] = geostaticErrors(s, K0);
    EXPECT_LE(vertical0, 1e-9 * scale);
    EXPECT_LE(lateral0, 1e-9 * scale);
    Case zero(drySandColumn("zeroStart", ""));
    Scene<2> z(zero);
    double t = 0, tz = 0, vmax = 0, vmaxZero = 0;
    while (t < 0.2) {
        t += s.advance(0.2 - t);
        vmax = std::max(vmax, largestSpeed(s));
    }
    while (tz < 0.2) {
        tz += z.advance(0.2 - tz);
        vmaxZero = std::max(vmaxZero, largestSpeed(z));
    }
    const double vertical = geostaticErrors(s, K0).first;
    std::printf("geostatic start: max |v| %.3g m/s (zero-stress start %.3g m/s), max |sigma_yy "
                "error| %.3f %% of rho g H after 0.2 s\n",
                vmax, vmaxZero, 100 * vertical / scale);
    EXPECT_LT(vmax, 0.1 * vmaxZero);
    EXPECT_LE(vertical, 0.02 * scale);
}

TEST(Geostatic, GeostaticStartNeedsGravity) {
    const std::string dir = drySandColumn("geostaticNoGravity", ", geostatic: {K0: 0.5}");
    test::setKey(dir, "constant/phaseProperties", "gravity", "[0, 0]");
    Case c(dir);
    try {
        Scene<2> s(c);
        FAIL() << "a geostatic start without gravity was accepted";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("geometry"), std::string::npos) << what;
        EXPECT_NE(what.find("K0"), std::string::npos) << what;
        EXPECT_NE(what.find("gravity"), std::string::npos) << what;
    }
}

} // namespace
