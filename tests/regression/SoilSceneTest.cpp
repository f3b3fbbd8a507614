// Soil scenes at coarse resolution (the granular collapse tutorial at dx = 0.01 m, to t = 0.4 s):
// - the dilatancy closure acts in the solver, on the skeleton's own phi_s (rho / rho~_s) through
//   the apparent friction angle theta + psi and the critical-state potential (beta = tan(psi) /
//   6): a loose packing (phi0 0.55 < phiEq 0.58) spreads farther than a dense one (phi0 0.60):
//   its centre of mass travels farther (measured 0.1278 against 0.1210 m); sheared particles
//   move at least a tenth of the way towards phiEq: 50 % of the loose ones compact (never past
//   phiEq: largest 0.5776), 24 % of the dense ones dilate against 18 % of the same packing
//   without a closure (the control: psi = 0, its phi_s moved by the flow's stretching and the
//   kernel's lattice error, docs/validation.md). About 20 % of every run is opened past both
//   at the flowing surface and front (down to phi 0.39), with or without the closure: tension
//   cracking at the cone's apex lets the SPH skeleton separate;
// - the wall slip condition matters: the same collapse on a smooth (free-slip) floor runs out
//   farther than on a rough (no-slip) one, and on the Coulomb contact farther at delta = 5 deg
//   than at the soil's own angle (measured 0.5787 against 0.4558 m);
// - the soil output: every array of the soil block reads back with VTK (stress tensor with nine
//   components and the plane-strain zz part, mean stress = -trace/3, plastic strain, phi, psi).

#include "io/Case.h"
#include "io/VtkInput.h"
#include "io/VtkOutput.h"
#include "solvers/Scene.h"
#include "solvers/materials/ElastoPlastic.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <algorithm>
#include <cmath>

using namespace tfsph;

namespace {

std::string collapse(const std::string& name) {
    auto dir = test::copyTutorial("granularCollapse2D", name);
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.01");
    return dir;
}

void withDilatancy(const std::string& dir, double phi0) {
    test::setKey(dir, "constant/phaseProperties", "phases.soil.phi0", fmt::format("{}", phi0));
    test::setKey(dir, "constant/phaseProperties", "phases.soil.dilatancy",
                 "{type: PailhaPouliquen, phiEq: 0.58}");
}

struct Outcome {
    double toe, psiMin, psiMax;
    double xMean; ///< the centre of mass
    /// phi_s: the extremes; the shares of the particles that moved towards phiEq (between phi0
    /// and phiEq) and that opened past both (below min(phi0, phiEq) - 0.01).
    double phiMin, phiMax, towardsShare, openedShare;
};

Outcome run(const std::string& dir, double until) {
    Case c(dir);
    Scene<2> s(c);
    double t = 0;
    while (t < until) t += s.advance(until - t);
    Outcome o{0, 1, -1, 0, 1, 0, 0, 0};
    const auto& soil = s.phase();
    const double share = 1.0 / static_cast<double>(soil.size());
    for (std::size_t i = 0; i < soil.size(); ++i) {
        o.toe = std::max(o.toe, soil.position()[i][0]);
        o.xMean += soil.position()[i][0] * share;
        o.psiMin = std::min(o.psiMin, soil.scalar("psi")[i]);
        o.psiMax = std::max(o.psiMax, soil.scalar("psi")[i]);
    }
    if (!soil.scalars().count("solidFraction")) return o;
    const double phi0 = c.phaseProperties().sub("phases").sub("soil").get<double>("phi0");
    // Moved towards phiEq: at least a tenth of the way from phi0 (beyond the elastic compression
    // under the pile, about 1e-4), and not past it.
    const double lo = std::min(phi0, 0.58), hi = std::max(phi0, 0.58);
    const double progress = 0.1 * (hi - lo);
    const auto& phi = soil.scalar("solidFraction");
    for (std::size_t i = 0; i < soil.size(); ++i) {
        o.phiMin = std::min(o.phiMin, phi[i]);
        o.phiMax = std::max(o.phiMax, phi[i]);
        const double moved = phi0 < 0.58 ? phi[i] - phi0 : phi0 - phi[i];
        if (moved >= progress && phi[i] >= lo - 1e-12 && phi[i] <= hi + 1e-12)
            o.towardsShare += share;
        if (phi[i] < lo - 0.01) o.openedShare += share;
    }
    return o;
}

TEST(SoilScene, LooseSoilRunsOutFartherThanDense) {
    auto loose = collapse("dilatancyLoose"), dense = collapse("dilatancyDense");
    withDilatancy(loose, 0.55);
    withDilatancy(dense, 0.60);
    // The control: the dense packing without a closure (psi = 0: isochoric plastic flow), whose
    // phi_s moves by elasticity and the kernel's lattice error alone.
    auto control = collapse("dilatancyNoneDense");
    test::setKey(control, "constant/phaseProperties", "phases.soil.phi0", "0.6");
    const auto l = run(loose, 0.4), d = run(dense, 0.4), c = run(control, 0.4);
    std::printf("without a closure (dense): moved towards phiEq %.3f, opened %.3f\n",
                c.towardsShare, c.openedShare);
    std::printf("centre of mass: loose %.4f m, dense %.4f m; phi loose [%.4f, %.4f], dense [%.4f, "
                "%.4f]; moved towards phiEq: loose %.3f, dense %.3f; opened past both: loose "
                "%.3f, dense %.3f\n",
                l.xMean, d.xMean, l.phiMin, l.phiMax, d.phiMin, d.phiMax, l.towardsShare,
                d.towardsShare, l.openedShare, d.openedShare);
    EXPECT_GT(l.xMean, d.xMean);
    // The sheared loose packing compacts towards phiEq and never past it (beyond the elastic
    // compression under the pile); the dense one dilates towards it and does not compact.
    EXPECT_GT(l.towardsShare, 0.3);
    EXPECT_LE(l.phiMax, 0.5805);
    EXPECT_GT(d.towardsShare, c.towardsShare + 0.03) << "the closure must dilate the dense soil";
    EXPECT_LE(d.phiMax, 0.601);
    EXPECT_LT(l.psiMin, 0.0);
    EXPECT_GT(d.psiMax, 0.0);
}

TEST(SoilScene, SmoothFloorRunsOutFartherThanRough) {
    // On the wall without a contact by its noSlip, on the Coulomb contact (the tutorial's) by
    // its friction angle.
    auto rough = collapse("floorRough"), smooth = collapse("floorSmooth");
    test::setKey(rough, "constant/boundaryConditions", "tank", "{type: dynamic, noSlip: true}");
    test::setKey(smooth, "constant/boundaryConditions", "tank", "{type: dynamic, noSlip: false}");
    auto coulombRough = collapse("floorCoulombRough"),
         coulombSmooth = collapse("floorCoulombSmooth");
    test::setKey(coulombSmooth, "constant/boundaryConditions", "tank.wallFriction",
                 "{type: Coulomb, frictionAngle: 5}");
    const auto r = run(rough, 0.4), s = run(smooth, 0.4);
    const auto cr = run(coulombRough, 0.4), cs = run(coulombSmooth, 0.4);
    std::printf("toe: rough %.4f m, smooth %.4f m; Coulomb at the soil's angle %.4f m, at 5 deg "
                "%.4f m\n",
                r.toe, s.toe, cr.toe, cs.toe);
    EXPECT_GT(s.toe, r.toe + 0.01);
    EXPECT_GT(cs.toe, cr.toe + 0.01);
}

TEST(SoilScene, OutputArraysReadBack) {
    auto dir = collapse("soilOutput");
    test::setKey(dir, "constant/phaseProperties", "phases.soil.phi0", "0.6");
    Case c(dir);
    Scene<2> s(c);
    for (int k = 0; k < 200; ++k) s.advance(1.0);
    PvdCollection pvd(dir + "/VTK", "soilOutput");
    s.write(pvd, 0.1, 0);
    VtpData d = readVtp(dir + "/VTK/soil/soil_000000.vtp");
    const auto& soil = s.phase();
    const double rho0 = c.phaseProperties().sub("phases").sub("soil").get<double>("rho0");
    ASSERT_EQ(d.points.size(), soil.size());
    for (const char* a : {"stress", "meanStress", "density", "mass", "plasticStrain", "psi",
                          "solidFraction", "velocity", "id"})
        ASSERT_TRUE(d.arrays.count(a)) << a;
    for (const char* a : {"pressure", "phi", "acceleration", "stress_xxRate"})
        EXPECT_FALSE(d.arrays.count(a)) << a << ": not a field of the soil's output";
    ASSERT_EQ(d.arrays.at("stress").first, 9);
    const auto& sigma = d.arrays.at("stress").second;
    const auto& p = d.arrays.at("meanStress").second;
    for (std::size_t i = 0; i < soil.size(); ++i) {
        const Tensor3 t = soilStress<2>(soil, i);
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 3; ++col) EXPECT_EQ(sigma[9 * i + 3 * r + col], t(r, col));
        EXPECT_DOUBLE_EQ(p[i], -t.trace() / 3.0);
        // the skeleton's own phi_s = rho / rho~_s, rho~_s = rho0 / phi0
        EXPECT_DOUBLE_EQ(d.arrays.at("solidFraction").second[i],
                         d.arrays.at("density").second[i] / (rho0 / 0.6));
    }
    EXPECT_LT(*std::min_element(sigma.begin(), sigma.end()), -100.0) << "no stress built up";
    VtpData w = readVtp(dir + "/VTK/tank/tank_000000.vtp");
    EXPECT_EQ(w.arrays.at("stress").first, 9);
    EXPECT_FALSE(w.arrays.count("mirrorVelocity")) << "the walls' scratch fields are not written";
}

} // namespace
