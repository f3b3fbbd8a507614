// A vertical cut in purely cohesive soil (frictionAngle 0, c = 2 kPa, rho0 = 2000 kg/m^3) against
// the left wall of a rough tank, the right face free. Reference: the critical height of a
// vertical cut H_c = 3.83 c / (rho0 g) = 0.39 m (Taylor's stability number, phi = 0).
// Metric at t = 0.6 s, dx = 0.02 m: a cut of 0.5 H_c stands (its toe moves < dx/2, its crest
// settles < dx, max |v| < 1e-2 m/s); a cut of 2 H_c fails (its toe moves > 5 dx).

#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>

using namespace tfsph;

namespace {

constexpr double kCohesion = 2000.0, kRho = 2000.0, kG = 9.81, kWidth = 0.4, kDx = 0.02;

std::string cutCase(const std::string& name, double H) {
    const std::string dir = test::scratchDir(name);
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 0.6\nwriteInterval: 0.6\n");
    test::writeFile(dir, "system/sphSchemes",
                    "phases:\n  soil:\n    artificialViscosity: {type: Monaghan, alpha: 0.1}\n"
                    "    artificialStress: {type: MonaghanGray}\n");
    test::writeFile(
        dir, "constant/phaseProperties",
        fmt::format("gravity: [0, -9.81]\nphases:\n  soil:\n    material: elastoPlastic\n"
                    "    rho0: {}\n    law: {{type: "
                    "DruckerPragerNonAssociated, E: 5.0e6, nu: 0.3, frictionAngle: 0, "
                    "cohesion: {}}}\n",
                    kRho, kCohesion));
    test::writeFile(dir, "constant/geometry",
                    fmt::format("dimension: 2\nparticleSpacing: {}\n"
                                "domain: {{min: [-0.1, -0.1], max: [2.5, {}]}}\n"
                                "blocks:\n  - {{name: cut, phase: soil, shape: box, min: [0, 0], "
                                "max: [{}, {}]}}\n"
                                "walls:\n  - {{name: tank, shape: tank, min: [0, 0], max: [2.4, "
                                "{}], open: [yMax]}}\n",
                                kDx, H + 0.1, kWidth, H, H));
    test::writeFile(dir, "constant/boundaryConditions", "tank: {type: dynamic, noSlip: true}\n");
    return dir;
}

struct CutResult {
    double toeShift, crestSettlement, vmax;
};

CutResult runCut(const std::string& name, double H) {
    Case c(cutCase(name, H));
    Scene<2> s(c);
    double t = 0;
    while (t < 0.6) t += s.advance(0.6 - t);
    CutResult r{0, 0, 0};
    double toe = 0, crest = 0;
    const auto& x = s.phase().position();
    for (std::size_t i = 0; i < x.size(); ++i) {
        toe = std::max(toe, x[i][0] + 0.5 * kDx);
        if (x[i][0] > kWidth - 2 * kDx && x[i][0] < kWidth) crest = std::max(crest, x[i][1]);
        r.vmax = std::max(r.vmax, s.phase().vector("velocity")[i].norm());
    }
    r.toeShift = toe - kWidth;
    r.crestSettlement = (H - 0.5 * kDx) - crest;
    std::printf("cut H = %.3f m: toe moved %.4f m, crest settled %.4f m, max |v| %.3g m/s\n", H,
                r.toeShift, r.crestSettlement, r.vmax);
    return r;
}

const double kCritical = 3.83 * kCohesion / (kRho * kG);

TEST(CohesiveCut, StandsBelowTheCriticalHeight) {
    const auto r = runCut("cutLow", 0.5 * kCritical);
    EXPECT_LT(r.toeShift, 0.5 * kDx);
    EXPECT_LT(r.crestSettlement, kDx);
    EXPECT_LT(r.vmax, 1e-2);
}

TEST(CohesiveCut, FailsAboveTheCriticalHeight) {
    const auto r = runCut("cutHigh", 2.0 * kCritical);
    EXPECT_GT(r.toeShift, 5 * kDx);
}

} // namespace
