// Stability where SPH soil methods fail, and determinism of the soil solver.
// - Tensile instability (Swegle et al. 1995; Gray, Monaghan & Swift 2001): an elastic soil
//   block in uniform tension (periodic in x and y, a 5 % step of the tension between its halves
//   as the seed). Without artificial stress particles clump: the closest pair falls below
//   dx / 2 within 0.1 s. With MonaghanGray artificial stress the lattice holds (closest pair
//   > 0.9 dx) and so does the tension (within 5 %).
// - Time step: a fixed soil.timeStep ten times the soil's CFL limit (sqrt(E/rho)-based) is never
//   run as asked: every step is reduced to the stable one and counted; a step below the limit
//   is taken exactly.
// - 1 and 2 OpenMP threads give bitwise-identical soil particles.

#include "io/Case.h"
#include "solvers/Scene.h"
#include "solvers/materials/ElastoPlastic.h"

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "ThreadSupport.h"

#include <cmath>
#include <limits>

using namespace tfsph;

namespace {

std::string tensionCase(const std::string& name, const std::string& artificialStress) {
    const std::string dir = test::scratchDir(name);
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 0.1\nwriteInterval: 0.1\n");
    test::writeFile(dir, "system/sphSchemes",
                    "phases:\n  soil:\n    artificialViscosity: {type: Monaghan, alpha: 0.1}\n"
                    "    artificialStress: {type: " +
                        artificialStress + "}\n");
    test::writeFile(
        dir, "constant/phaseProperties",
        "gravity: [0, 0]\nphases:\n  soil:\n    material: elastoPlastic\n    rho0: 2000\n"
        "    law: {type: linearElastic, E: 1.0e7, nu: 0.3}\n");
    test::writeFile(dir, "constant/geometry",
                    "dimension: 2\nparticleSpacing: 0.01\ndomain: {min: [0, 0], max: [0.3, 0.3]}\n"
                    "blocks:\n"
                    "  - {name: left, phase: soil, shape: box, min: [0, 0], max: [0.15, 0.3],\n"
                    "     initialStress: [2.0e5, 2.0e5, 2.0e5, 0]}\n"
                    "  - {name: right, phase: soil, shape: box, min: [0.15, 0], max: [0.3, 0.3],\n"
                    "     initialStress: [2.1e5, 2.1e5, 2.1e5, 0]}\n");
    test::writeFile(dir, "constant/boundaryConditions", "periodic: [x, y]\n");
    return dir;
}

/// The closest pair distance over the periodic box (minimum image), in units of dx.
double closestPair(const Scene<2>& s, double period) {
    const auto& x = s.phase().position();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = i + 1; j < x.size(); ++j) {
            Vec<2> d = x[i] - x[j];
            for (int k = 0; k < 2; ++k) d[k] -= period * std::round(d[k] / period);
            best = std::min(best, d.norm());
        }
    return best / s.dx();
}

struct TensionResult {
    double closest, meanTension;
};

TensionResult runTension(const std::string& name, const std::string& artificialStress) {
    Case c(tensionCase(name, artificialStress));
    Scene<2> s(c);
    double t = 0, closest = std::numeric_limits<double>::infinity();
    for (int k = 0; t < 0.1; ++k) {
        t += s.advance(0.1 - t);
        if (k % 200 == 0) closest = std::min(closest, closestPair(s, 0.3));
    }
    closest = std::min(closest, closestPair(s, 0.3));
    double tension = 0;
    for (std::size_t i = 0; i < s.phase().size(); ++i) tension += soilStress<2>(s.phase(), i)(0, 0);
    return {closest, tension / s.phase().size()};
}

TEST(SoilStability, TensileInstabilityAppearsWithoutArtificialStressOnly) {
    const auto plain = runTension("tensionPlain", "none");
    const auto fixed = runTension("tensionArtificialStress", "MonaghanGray");
    std::printf("closest pair / dx: %.3f without, %.3f with artificial stress; mean sigma_xx "
                "%.4g, %.4g Pa\n",
                plain.closest, fixed.closest, plain.meanTension, fixed.meanTension);
    EXPECT_LT(plain.closest, 0.5) << "the scene no longer triggers the tensile instability";
    EXPECT_GT(fixed.closest, 0.9) << "artificial stress no longer prevents clumping";
    EXPECT_NEAR(fixed.meanTension, 2.05e5, 0.05 * 2.05e5);
}

std::string collapseCase(const std::string& name) {
    auto dir = test::copyTutorial("granularCollapse2D", name);
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.01");
    return dir;
}

TEST(SoilStability, TimeStepAboveTheSoilCflLimitIsReduced) {
    auto dir = collapseCase("timeStepTooLarge");
    const Case probeCase(dir);
    Scene<2> probe(probeCase);
    const double stable = probe.estimatedTimeStep();
    // cfl h / sqrt(E / rho0) is the acoustic limit the solver must respect
    EXPECT_NEAR(stable, 0.2 * probe.h() / std::sqrt(5.84e6 / 2040.0), 1e-12);

    test::setKey(dir, "system/sphSchemes", "phases.soil.timeStep", fmt::format("{}", 10 * stable));
    Case c(dir);
    Scene<2> s(c);
    double vmax = 0;
    for (int k = 0; k < 300; ++k) {
        const double dt = s.advance(1.0);
        ASSERT_LE(dt, 1.01 * stable) << "a step above the CFL limit was taken";
    }
    for (const auto& v : s.phase().vector("velocity")) vmax = std::max(vmax, v.norm());
    EXPECT_EQ(s.reducedSteps(), 300);
    EXPECT_TRUE(std::isfinite(vmax));
    EXPECT_LT(vmax, 1.0);

    test::setKey(dir, "system/sphSchemes", "phases.soil.timeStep", fmt::format("{}", 0.5 * stable));
    Case c2(dir);
    Scene<2> s2(c2);
    for (int k = 0; k < 50; ++k) EXPECT_DOUBLE_EQ(s2.advance(1.0), 0.5 * stable);
    EXPECT_EQ(s2.reducedSteps(), 0);
}

test::FieldsById soilAfter(const std::string& dir, int threads, int steps) {
    test::useThreads(threads);
    Case c(dir);
    Scene<2> s(c);
    for (int k = 0; k < steps; ++k) s.advance(1.0);
    test::useThreads(2);
    return test::fieldsById(s.phase());
}

TEST(SoilStability, OneAndTwoThreadsBitwiseIdentical) {
    auto dir = collapseCase("soilDeterminism");
    test::expectBitwiseEqual(soilAfter(dir, 1, 400), soilAfter(dir, 2, 400));
}

} // namespace
