// The two-fluid water-soil mixture (seed paper Eqs. 4, 18-24; TwoFluidMixture).
//
// Saturated soil at rest under water (issue 10, validation 1): a soil layer of Table 1 (rho~_s
// 2700 kg/m^3, phi_s0 0.6, k 1e-3 m/s) under a water column, periodic sides, on a free-slip
// floor, started hydrostatic and geostatic (submerged weight) and run 0.2 s undamped.
// Reference: the pore pressure p = rho_w g (H_w - y) at every water particle, the soil's
// effective vertical stress sigma'_yy = -phi_s (rho~_s - rho_w) g (H_s - y) at every soil
// particle. Metric and tolerance: max |p - ref| <= 2 % of rho_w g H_w; max |sigma'_yy - ref|
// <= 2 % of its value at the floor; max speed < 1 % of sqrt(g H_w).
//
// Momentum audit (validation 5): a closed (periodic), gravity-free box of water with a soil
// patch, both with random velocities: with the exchange form of the pore-pressure force the
// total momentum of water plus soil after 300 steps equals the initial one to round-off (1e-6 of
// sum m |v|; a missing reaction of the pressure share or the drag changes it by order 1e-2);
// with the paper's relative form it drifts by its discretisation error, below 1e-2.
//
// A floor that does not drag (regression): soil and water sliding together along a smooth floor
// keep their speed; a wall that drags the soil as if its pore water were at rest brakes them.
//
// Darcy seepage (validation 2): a periodic column (L = 0.3 m) of water through a soil layer
// (L_s = 0.1 m, Table 1) held by a screen that acts on the soil only; gravity drives the flow,
// and periodicity makes the head loss across the layer rho_w g L: the Darcy flux must reach
// k i with i = L / L_s. Metric: the mean phi_l v_y of the water inside the layer, averaged over
// 0.3-0.6 s, against -k i, for k = 1e-2 and 5e-3 m/s; tolerance 3 %, steady (the two halves of
// the average within 2 % of k i), the soil held (in 0.3 s it moves less than 1 % of the water
// through it). The water's
// compressibility stores flux for R C = (rho_w g L_s / k) (L / (rho_w c0^2)) = 0.07 s and
// 0.15 s before the flow is steady (c0 = 20 m/s; at k = 1e-3 m/s it would be 0.74 s; a stiffer
// c0 turns the kernel's lattice error in Eq. 23 into pressure, c0^2 rho~ dphi / phi).
//
// Submerged granular collapse, dense against loose (validation 4; Rondon, Pouliquen &
// Aussillous 2011, reproduced with this model by Wang et al. 2017a): a 5 cm column under water,
// phi_s0 = 0.55 (loose) and 0.60 (dense), phi_eq = 0.58, 0.2 s at dx = 5 mm. The dense column
// must run out at most 0.6 times as far, more slowly, with a negative mean excess pore pressure
// under it (it dilates and sucks water in) and a positive one under the loose column (it
// compacts and expels water).
//
// Drag stability (regression): at k = 1e-6 m/s the drag relaxes the slip in 1e-7 s; with the
// drag time-step limit (dragNumber 1) the column stays at rest, past it (dragNumber 8, an
// explicit step 8 times the relaxation time) it blows up.

#include "core/Error.h"
#include "io/Case.h"
#include "solvers/Scene.h"
#include "solvers/materials/ElastoPlastic.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <random>
#include <unordered_map>

using namespace tfsph;

namespace {

constexpr double kG = 9.81, kRhoW = 1000.0, kRhoS = 2700.0, kPhi = 0.6;
constexpr double kHs = 0.1, kHw = 0.2, kDx = 0.005, kWidth = 0.1;

/// The saturated column; `drag` the drag dictionary, `schemes` extra keys of the mixture's
/// schemes.
std::string saturatedColumn(const std::string& name, const std::string& drag,
                            const std::string& schemes, const std::string& form = "relative") {
    const std::string dir = test::scratchDir(name);
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 0.2\nwriteInterval: 0.2\n");
    test::writeFile(dir, "system/sphSchemes",
                    fmt::format("interactions:\n  mixture: {{{}}}\n", schemes));
    test::writeFile(
        dir, "constant/phaseProperties",
        fmt::format("gravity: [0, -9.81]\nphases:\n"
                    "  water:\n    material: weaklyCompressible\n    rho0: {}\n    c0: 20\n"
                    "    viscosity: {{type: MorrisLaminar, nu: 1.0e-6}}\n"
                    "  soil:\n    material: elastoPlastic\n    rho0: {}\n    phi0: {}\n"
                    "    law: {{type: DruckerPragerNonAssociated, E: 1.0e7, nu: 0.3, "
                    "frictionAngle: 20}}\n"
                    "interactions:\n  mixture:\n    type: twoFluidMixture\n"
                    "    phases: [water, soil]\n    drag: {}\n    porePressure: {}\n",
                    kRhoW, kPhi * kRhoS, kPhi, drag, form));
    test::writeFile(
        dir, "constant/geometry",
        fmt::format("dimension: 2\nparticleSpacing: {}\ndomain: {{min: [0, -0.05], max: [{}, "
                    "0.3]}}\nblocks:\n"
                    "  - {{name: water, phase: water, shape: box, min: [0, 0], max: [{}, {}]}}\n"
                    "  - {{name: bed, phase: soil, shape: box, min: [0, 0], max: [{}, {}], "
                    "geostatic: {{K0: 0.658}}}}\n"
                    "walls:\n  - {{name: floor, shape: box, min: [0, -0.05], max: [{}, 0]}}\n",
                    kDx, kWidth, kWidth, kHw, kWidth, kHs, kWidth));
    test::writeFile(dir, "constant/boundaryConditions",
                    "periodic: [x]\nfloor: {type: dynamic, noSlip: false}\n");
    return dir;
}

struct AtRestErrors {
    double pressure, stress, speed;
};

AtRestErrors atRestErrors(const Scene<2>& s) {
    AtRestErrors e{0, 0, 0};
    const auto& water = s.phase(0);
    for (std::size_t a = 0; a < water.size(); ++a) {
        const double ref = kRhoW * kG * (kHw - water.position()[a][1]);
        e.pressure = std::max(e.pressure, std::abs(water.scalar("pressure")[a] - ref));
        e.speed = std::max(e.speed, water.vector("velocity")[a].norm());
    }
    const auto& soil = s.phase(1);
    for (std::size_t i = 0; i < soil.size(); ++i) {
        const double ref = -kPhi * (kRhoS - kRhoW) * kG * (kHs - soil.position()[i][1]);
        e.stress = std::max(e.stress, std::abs(soilStress<2>(soil, i)(1, 1) - ref));
        e.speed = std::max(e.speed, soil.vector("velocity")[i].norm());
    }
    return e;
}

void runTo(Scene<2>& s, double end) {
    double t = s.time();
    while (t < end) t += s.advance(end - t);
}

void checkSaturatedAtRest(const std::string& form) {
    Case c(saturatedColumn("saturatedAtRest_" + form,
                           "{type: Darcy, hydraulicConductivity: 1.0e-3}", "", form));
    Scene<2> s(c);
    // phi_l in the bed is 1 - phi_s0 by Eq. 23 (away from its surface).
    const auto& water = s.phase(0);
    for (std::size_t a = 0; a < water.size(); ++a) {
        const double y = water.position()[a][1];
        if (y < kHs - 0.02) {
            EXPECT_NEAR(water.scalar("liquidFraction")[a], 1.0 - kPhi, 0.01) << "y " << y;
        }
    }
    runTo(s, 0.2);
    const AtRestErrors e = atRestErrors(s);
    const double pScale = kRhoW * kG * kHw, sScale = kPhi * (kRhoS - kRhoW) * kG * kHs;
    std::printf("saturated column at rest (porePressure %s) after 0.2 s: max |p - rho_w g (H_w - "
                "y)| %.2f %% of rho_w g H_w, max |sigma'_yy - ref| %.2f %% of the buoyant weight "
                "at the floor, max speed %.3g m/s (%.3f %% of sqrt(g H_w))\n",
                form.c_str(), 100 * e.pressure / pScale, 100 * e.stress / sScale, e.speed,
                100 * e.speed / std::sqrt(kG * kHw));
    EXPECT_LE(e.pressure, 0.02 * pScale);
    EXPECT_LE(e.stress, 0.02 * sScale);
    EXPECT_LT(e.speed, 0.01 * std::sqrt(kG * kHw));
}

TEST(Mixture, SaturatedSoilAtRest) {
    checkSaturatedAtRest("relative");
}
TEST(Mixture, SaturatedSoilAtRestExchangeForm) {
    checkSaturatedAtRest("exchange");
}

/// Total momentum of water plus soil, and sum m |v| (the scale of its round-off).
std::pair<Vec<2>, double> momentum(const Scene<2>& s) {
    Vec<2> p = Vec<2>::Zero();
    double scale = 0;
    for (std::size_t k = 0; k < 2; ++k) {
        const auto& set = s.phase(k);
        for (std::size_t i = 0; i < set.size(); ++i) {
            p += set.scalar("mass")[i] * set.vector("velocity")[i];
            scale += set.scalar("mass")[i] * set.vector("velocity")[i].norm();
        }
    }
    return {p, scale};
}

/// A closed (periodic), gravity-free box of water with a soil patch, both with random velocities,
/// the pore-pressure force in `form`; returns |P - P0| / sum m |v| after 300 steps and checks
/// that the coupling did move momentum between the phases.
double momentumDrift(const std::string& form) {
    const std::string dir = test::scratchDir("mixtureMomentum_" + form);
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 1\nwriteInterval: 1\n");
    test::writeFile(dir, "system/sphSchemes",
                    "phases:\n  soil:\n    artificialViscosity: {type: Monaghan, alpha: 0.1}\n");
    test::writeFile(dir, "constant/phaseProperties",
                    fmt::format("gravity: [0, 0]\nphases:\n"
                                "  water:\n    material: weaklyCompressible\n    rho0: 1000\n"
                                "    c0: 20\n"
                                "  soil:\n    material: elastoPlastic\n    rho0: 1620\n"
                                "    phi0: 0.6\n    law: {{type: DruckerPragerNonAssociated, E: "
                                "1.0e6, nu: 0.3, frictionAngle: 20}}\n"
                                "interactions:\n  mixture: {{type: twoFluidMixture, phases: "
                                "[water, soil], porePressure: {}, drag: {{type: Darcy, "
                                "hydraulicConductivity: 1.0e-2}}}}\n",
                                form));
    test::writeFile(dir, "constant/geometry",
                    "dimension: 2\nparticleSpacing: 0.01\ndomain: {min: [0, 0], max: [0.2, "
                    "0.2]}\nblocks:\n"
                    "  - {name: water, phase: water, shape: box, min: [0, 0], max: [0.2, 0.2]}\n"
                    "  - {name: patch, phase: soil, shape: box, min: [0.05, 0.05], max: [0.15, "
                    "0.12]}\n");
    test::writeFile(dir, "constant/boundaryConditions", "periodic: [x, y]\n");
    Case c(dir);
    Scene<2> s(c);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (std::size_t k = 0; k < 2; ++k)
        for (auto& v : s.phase(k).vector("velocity")) v = Vec<2>(u(gen), u(gen));
    auto soilMomentum = [&] {
        Vec<2> p = Vec<2>::Zero();
        for (std::size_t i = 0; i < s.phase(1).size(); ++i)
            p += s.phase(1).scalar("mass")[i] * s.phase(1).vector("velocity")[i];
        return p;
    };
    const auto [p0, scale] = momentum(s);
    const Vec<2> soil0 = soilMomentum();
    for (int step = 0; step < 300; ++step) s.advance(1.0);
    const double exchanged = (soilMomentum() - soil0).norm();
    const double drift = (momentum(s).first - p0).norm();
    std::printf(
        "closed mixture, porePressure %s, 300 steps (%.3g s): |P - P0| = %.3g = %.3g of sum "
        "m|v| = %.3g; the soil's own momentum changed by %.3g\n",
        form.c_str(), s.time(), drift, drift / scale, scale, exchanged);
    EXPECT_GT(exchanged, 1e-3 * scale) << "the coupling exchanged no momentum: the test is void";
    return drift / scale;
}

TEST(Mixture, MomentumOfAClosedMixtureIsConservedByTheExchangeForm) {
    EXPECT_LE(momentumDrift("exchange"), 1e-6);
}

// The paper's forms (Eq. 18 for the water, Eqs. 19-22 for the soil) are not each other's
// reaction: the momentum drifts by their discretisation error (measured 1.9e-3 of sum m |v| in
// 300 steps for the relative form); the bound says when that grows.
TEST(Mixture, MomentumDriftOfThePapersFormIsSmall) {
    EXPECT_LE(momentumDrift("relative"), 1e-2);
}

/// A saturated soil layer (0.05 m, k = 1e-3 m/s) under water (0.1 m), gravity-free, periodic
/// sides, on a smooth floor (dynamic, noSlip: false, no friction contact); both phases start
/// sliding together at 0.1 m/s along the floor. Returns the mean speed of the soil's two rows
/// next to the floor after 0.02 s, over 0.1 m/s.
double floorRowsSpeed(const std::string& name, const std::string& dragSlip) {
    const std::string dir = test::scratchDir(name);
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 0.02\nwriteInterval: 0.02\n");
    test::writeFile(dir, "system/sphSchemes",
                    fmt::format("interactions:\n  mixture: {{dragSlip: {}}}\n", dragSlip));
    test::writeFile(dir, "constant/phaseProperties",
                    "gravity: [0, 0]\nphases:\n"
                    "  water:\n    material: weaklyCompressible\n    rho0: 1000\n    c0: 20\n"
                    "    viscosity: {type: MorrisLaminar, nu: 1.0e-6}\n"
                    "  soil:\n    material: elastoPlastic\n    rho0: 1620\n    phi0: 0.6\n"
                    "    law: {type: DruckerPragerNonAssociated, E: 1.0e6, nu: 0.3, "
                    "frictionAngle: 20}\n"
                    "interactions:\n  mixture: {type: twoFluidMixture, phases: [water, soil], "
                    "drag: {type: Darcy, hydraulicConductivity: 1.0e-3}}\n");
    test::writeFile(dir, "constant/geometry",
                    "dimension: 2\nparticleSpacing: 0.005\ndomain: {min: [0, -0.03], max: [0.1, "
                    "0.15]}\nblocks:\n"
                    "  - {name: water, phase: water, shape: box, min: [0, 0], max: [0.1, 0.1]}\n"
                    "  - {name: bed, phase: soil, shape: box, min: [0, 0], max: [0.1, 0.05]}\n"
                    "walls:\n  - {name: floor, shape: box, min: [0, -0.03], max: [0.1, 0]}\n");
    test::writeFile(dir, "constant/boundaryConditions",
                    "periodic: [x]\nfloor: {type: dynamic, noSlip: false}\n");
    Case c(dir);
    Scene<2> s(c);
    constexpr double v0 = 0.1;
    for (std::size_t k = 0; k < 2; ++k)
        for (auto& v : s.phase(k).vector("velocity")) v = Vec<2>(v0, 0.0);
    runTo(s, 0.02);
    const auto& soil = s.phase(1);
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < soil.size(); ++i)
        if (soil.position()[i][1] < 0.01) {
            sum += soil.vector("velocity")[i][0];
            ++count;
        }
    const double speed = sum / count / v0;
    std::printf("soil sliding with its water on a smooth floor, dragSlip %s: its two rows at "
                "the floor at %.4f of the start's speed after 0.02 s\n",
                dragSlip.c_str(), speed);
    return speed;
}

// Reference: water and soil sliding together feel no drag (Eq. 4: no slip, no force), and a
// smooth floor without a friction contact holds nothing back: the rows at the floor keep their
// speed. A wall that drags the soil as if its pore water were at rest (the pairwise slip
// v_wall - v_i, and the interpolated slip before the walls took the particle's own) brakes
// them: a friction C_d v over the kernel's overlap with the floor, which shrinks with h and
// held the submerged collapse back (docs/benchmarks.md). Tolerance: within 1 % of the start's
// speed; the pairwise control below 0.9.
TEST(Mixture, AFloorDoesNotDragSoilThatSlidesWithItsWater) {
    EXPECT_GT(floorRowsSpeed("mixtureFloorSlide", "interpolated"), 0.99);
    EXPECT_LT(floorRowsSpeed("mixtureFloorSlidePairwise", "pairwise"), 0.9);
}

/// A periodic column (x and y) of water, L = 0.3 m, through a soil layer L_s = 0.1 m held by a
/// screen that acts on the soil alone: gravity drives the water down through it.
std::string seepageColumn(const std::string& name, double k) {
    const std::string dir = test::scratchDir(name);
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 1\nwriteInterval: 1\n");
    test::writeFile(dir, "system/sphSchemes",
                    "phases:\n  water:\n    artificialViscosity: {type: Monaghan, alpha: 0.1}\n");
    test::writeFile(
        dir, "constant/phaseProperties",
        fmt::format("gravity: [0, -9.81]\nphases:\n"
                    "  water:\n    material: weaklyCompressible\n    rho0: {}\n    c0: 20\n"
                    "    viscosity: {{type: MorrisLaminar, nu: 1.0e-6}}\n"
                    "  soil:\n    material: elastoPlastic\n    rho0: {}\n    phi0: {}\n"
                    "    dampingCoefficient: 200\n"
                    "    law: {{type: linearElastic, E: 1.0e6, nu: 0.3}}\n"
                    "interactions:\n  mixture:\n    type: twoFluidMixture\n"
                    "    phases: [water, soil]\n"
                    "    drag: {{type: Darcy, hydraulicConductivity: {}}}\n",
                    kRhoW, kPhi * kRhoS, kPhi, k));
    test::writeFile(dir, "constant/geometry",
                    fmt::format("dimension: 2\nparticleSpacing: {}\ndomain: {{min: [0, 0], max: "
                                "[0.05, 0.3]}}\nblocks:\n"
                                "  - {{name: water, phase: water, shape: box, min: [0, 0], max: "
                                "[0.05, 0.3], hydrostatic: false}}\n"
                                "  - {{name: layer, phase: soil, shape: box, min: [0, 0.05], max: "
                                "[0.05, 0.15]}}\n"
                                "walls:\n  - {{name: screen, shape: box, min: [0, 0.03], max: "
                                "[0.05, 0.05]}}\n",
                                kDx));
    test::writeFile(dir, "constant/boundaryConditions",
                    "periodic: [x, y]\nscreen: {type: dynamic, noSlip: false, phases: [soil]}\n");
    return dir;
}

/// The Darcy flux q = phi_l (v_l - v_s) through the layer: the mean phi_l v_y of the water
/// particles inside it (0.07 m < y < 0.13 m, 4 dx from its faces) [m/s].
double layerFlux(const Scene<2>& s) {
    const auto& water = s.phase(0);
    double q = 0;
    int n = 0;
    for (std::size_t a = 0; a < water.size(); ++a) {
        const double y = water.position()[a][1];
        if (y < 0.07 || y > 0.13) continue;
        q += water.scalar("liquidFraction")[a] * water.vector("velocity")[a][1];
        ++n;
    }
    return q / n;
}

double meanSoilHeight(const Scene<2>& s) {
    double y = 0;
    for (const auto& x : s.phase(1).position()) y += x[1];
    return y / static_cast<double>(s.phase(1).size());
}

void checkSeepage(double k) {
    Case c(seepageColumn(fmt::format("seepage_{}", k), k));
    Scene<2> s(c);
    runTo(s, 0.3);
    // The clear water sloshes about the mean flux (its compressibility against the layer's
    // resistance); the layer's flux is the Darcy one: averaged over 0.3-0.6 s.
    std::vector<double> q;
    const double soil0 = meanSoilHeight(s);
    for (int k = 1; k <= 30; ++k) {
        runTo(s, 0.3 + 0.01 * k);
        q.push_back(layerFlux(s));
    }
    const double soilMoved = std::abs(meanSoilHeight(s) - soil0);
    auto mean = [&](std::size_t from, std::size_t to) {
        double sum = 0;
        for (std::size_t k = from; k < to; ++k) sum += q[k];
        return sum / static_cast<double>(to - from);
    };
    const double all = mean(0, q.size()), first = mean(0, 15), second = mean(15, 30);
    const double expected = -k * 0.3 / 0.1; // q = k i, i = L / L_s of the periodic column
    const double waterMoved = std::abs(all) / (1.0 - kPhi) * 0.3;
    std::printf("Darcy seepage, k = %g m/s: flux through the layer %.4g m/s (0.3-0.45 s %.4g, "
                "0.45-0.6 s %.4g), k i = %.4g m/s (error %.2f %%); in 0.3 s the soil moved %.2g "
                "m, the water in it %.2g m\n",
                k, all, first, second, expected, 100 * (all / expected - 1), soilMoved, waterMoved);
    EXPECT_NEAR(all, expected, 0.03 * std::abs(expected));
    EXPECT_NEAR(first, second, 0.02 * std::abs(expected)) << "not steady";
    EXPECT_LT(soilMoved, 0.01 * waterMoved) << "the screen does not hold the soil";
}

TEST(Mixture, DarcySeepageThroughAHeldSoilLayer) {
    checkSeepage(1e-2);
    checkSeepage(5e-3);
}

/// A soil column 0.05 m x 0.05 m at the left wall of a tank under 0.15 m of water (Table 1's
/// grains, k = 1e-3 m/s, friction angle 20 deg, Pailha-Pouliquen dilatancy with phi_eq = 0.58,
/// the water's laminar viscosity of Table 1), packed at `phi0`; the soil slides on the tank by
/// Coulomb friction, as tutorials/submergedCollapse2D's.
std::string submergedCollapse(const std::string& name, double phi0) {
    const std::string dir = test::scratchDir(name);
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 1\nwriteInterval: 1\n");
    test::writeFile(dir, "system/sphSchemes",
                    "phases:\n  water:\n    artificialViscosity: {type: none}\n"
                    "  soil:\n    artificialViscosity: {type: Monaghan, alpha: 0.1}\n");
    test::writeFile(
        dir, "constant/phaseProperties",
        fmt::format("gravity: [0, -9.81]\nphases:\n"
                    "  water:\n    material: weaklyCompressible\n    rho0: {}\n    c0: 20\n"
                    "    viscosity: {{type: MorrisLaminar, nu: 1.0e-6}}\n"
                    "  soil:\n    material: elastoPlastic\n    rho0: {}\n    phi0: {}\n"
                    "    law: {{type: DruckerPragerNonAssociated, E: 1.0e6, nu: 0.3, "
                    "frictionAngle: 20}}\n"
                    "    dilatancy: {{type: PailhaPouliquen, K3: 4.09, phiEq: 0.58, "
                    "nonlocalLength: 0.01, nonlocalWeight: 2}}\n"
                    "interactions:\n  mixture:\n    type: twoFluidMixture\n"
                    "    phases: [water, soil]\n"
                    "    drag: {{type: Darcy, hydraulicConductivity: 1.0e-3}}\n",
                    kRhoW, phi0 * kRhoS, phi0));
    test::writeFile(dir, "constant/geometry",
                    "dimension: 2\nparticleSpacing: 0.005\ndomain: {min: [-0.03, -0.03], max: "
                    "[0.43, 0.2]}\nblocks:\n"
                    "  - {name: water, phase: water, shape: box, min: [0, 0], max: [0.4, 0.15]}\n"
                    "  - {name: column, phase: soil, shape: box, min: [0, 0], max: [0.05, 0.05], "
                    "geostatic: {K0: 0.66}}\n"
                    "walls:\n  - {name: tank, shape: tank, min: [0, 0], max: [0.4, 0.18], open: "
                    "[yMax]}\n");
    test::writeFile(dir, "constant/boundaryConditions",
                    "tank: {type: dynamic, noSlip: true, wallFriction: {type: Coulomb, "
                    "normalDamping: 1}}\n");
    return dir;
}

struct Collapse {
    double runout, maxSpeed, basalExcessPressure; ///< runout gain, its largest speed, mean p_e
};

/// 0.2 s of the collapse: the runout gain (the farthest soil particle beyond its start), the
/// largest soil speed, and the mean over 0.02-0.2 s of the excess pore pressure p - rho_w g
/// (H_w - y) at the water particles under the column (x < 0.05 m, y < 0.02 m).
Collapse runCollapse(double phi0) {
    Case c(submergedCollapse(fmt::format("submergedCollapse_{}", phi0), phi0));
    Scene<2> s(c);
    auto runout = [&] {
        double x = 0;
        for (const auto& p : s.phase(1).position()) x = std::max(x, p[0]);
        return x;
    };
    const double start = runout();
    Collapse out{0, 0, 0};
    int samples = 0;
    for (int k = 1; k <= 10; ++k) {
        runTo(s, 0.02 * k);
        const auto& water = s.phase(0);
        double sum = 0;
        int n = 0;
        for (std::size_t a = 0; a < water.size(); ++a) {
            const Vec<2>& x = water.position()[a];
            if (x[0] > 0.05 || x[1] > 0.02) continue;
            sum += water.scalar("pressure")[a] - kRhoW * kG * (0.15 - x[1]);
            ++n;
        }
        out.basalExcessPressure += sum / n;
        ++samples;
        for (const auto& v : s.phase(1).vector("velocity"))
            out.maxSpeed = std::max(out.maxSpeed, v.norm());
    }
    out.basalExcessPressure /= samples;
    out.runout = runout() - start;
    return out;
}

TEST(Mixture, SubmergedCollapseDenseAgainstLoose) {
    const Collapse loose = runCollapse(0.55), dense = runCollapse(0.60);
    std::printf("submerged collapse, 0.2 s: runout gain %.2f mm loose (phi0 0.55), %.2f mm dense "
                "(0.60), ratio %.2f; largest speed %.3g and %.3g m/s; mean basal excess pore "
                "pressure %+.0f and %+.0f Pa\n",
                1e3 * loose.runout, 1e3 * dense.runout, dense.runout / loose.runout, loose.maxSpeed,
                dense.maxSpeed, loose.basalExcessPressure, dense.basalExcessPressure);
    EXPECT_LE(dense.runout, 0.6 * loose.runout);
    EXPECT_LT(dense.maxSpeed, loose.maxSpeed);
    EXPECT_LT(dense.basalExcessPressure, 0.0);
    EXPECT_GT(loose.basalExcessPressure, 0.0);
}

// The dense column at the tutorial's spacing against the finest runs of the convergence study,
// while it flows and once its deposit has stopped. At 0.6 s
// (benchmarks/results/submergedCollapseNonlocal_l10mm_m2_noWaterAV_dense4.md: the centre of mass
// moves 6.82, 8.31 and 9.25 mm at dx = 5, 2.5 and 1.25 mm, the two finest within 10 %) the metric
// is the shift in x of the soil's centre of mass, within 30 % of the 1.25 mm run's 9.25 mm (5 mm
// is 26 % short of it); the model before (psi of the particle's own phi_s, the water's artificial
// viscosity alpha = 0.1) moved 5.03 mm here against 10.77 mm at 1.25 mm and fails. At 2 s
// (benchmarks/results/submergedCollapseLong.md: 3.40, 13.00 and 13.31 mm at dx = 10, 5 and
// 2.5 mm, order 5.0, the deposit still from about 1.3 s) the shift is within 10 % of the 2.5 mm
// run's 13.31 mm (the bound on the two finest; this case: 12.86 mm), and it has stopped: it
// moves by less than 2 % of itself over 1.8-2 s (0.5 % at 5 mm; at 10 mm, still creeping, 7 %).
TEST(Mixture, SubmergedDenseColumnAtTheTutorialsSpacingIsNearItsFinestRun) {
    Case c(submergedCollapse("submergedCollapseDense0.6s", 0.60));
    Scene<2> s(c);
    auto centre = [&] {
        double sum = 0;
        for (const auto& p : s.phase(1).position()) sum += p[0];
        return sum / static_cast<double>(s.phase(1).size());
    };
    const double start = centre();
    runTo(s, 0.6);
    const double shift = centre() - start, finest = 9.25e-3;
    std::printf("dense submerged column, 0.6 s, dx 5 mm: centre of mass moved %.2f mm (the 1.25 mm "
                "run: %.2f mm, %.0f %% short)\n",
                1e3 * shift, 1e3 * finest, 100 * (1 - shift / finest));
    EXPECT_NEAR(shift, finest, 0.3 * finest);
    runTo(s, 1.8);
    const double before = centre() - start;
    runTo(s, 2.0);
    const double deposit = centre() - start, finestDeposit = 13.31e-3;
    std::printf("its deposit, 2 s: centre of mass moved %.2f mm (the 2.5 mm run: %.2f mm, %+.1f "
                "%%), %.2f mm over 1.8-2 s\n",
                1e3 * deposit, 1e3 * finestDeposit, 100 * (deposit / finestDeposit - 1),
                1e3 * (deposit - before));
    EXPECT_NEAR(deposit, finestDeposit, 0.1 * finestDeposit);
    EXPECT_LT(std::abs(deposit - before), 0.02 * deposit);
}

/// The largest |p_after - p_before| of one step at the water particles in the soil column's
/// footprint (x < 0.05 m, y < 0.05 m), matched by id.
double largestPressureStep(Scene<2>& s) {
    const auto& water = s.phase(0);
    std::unordered_map<Index, double> before;
    for (std::size_t a = 0; a < water.size(); ++a)
        before[water.id()[a]] = water.scalar("pressure")[a];
    s.advance(1.0);
    double largest = 0.0;
    for (std::size_t a = 0; a < water.size(); ++a) {
        const Vec<2>& x = water.position()[a];
        const auto it = before.find(water.id()[a]);
        if (x[0] > 0.05 || x[1] > 0.05 || it == before.end()) continue;
        largest = std::max(largest, std::abs(water.scalar("pressure")[a] - it->second));
    }
    return largest;
}

TEST(Mixture, ReinitialisationDoesNotKickThePorePressure) {
    // The loose submerged collapse (above) while it flows, steps 400-800: the water's phi_l is
    // reinitialised by Eq. 23 every 40 steps at its intrinsic density. Reference: the effective
    // stress at the column's base, phi0 (rho~_s - rho_w) g H = 0.55 x 1700 x 9.81 x 0.05 = 459 Pa.
    // Metric: the largest pore-pressure change in the column of a reinitialising step beyond the
    // largest of the ordinary steps around it; tolerance 1 % of it (4.6 Pa).
    Case c(submergedCollapse("reinitialisation", 0.55));
    Scene<2> s(c);
    for (int k = 0; k < 400; ++k) s.advance(1.0);
    const double base = 0.55 * (kRhoS - kRhoW) * kG * 0.05;
    double reinitialising = 0.0, ordinary = 0.0;
    for (long step = 400; step < 800; ++step) {
        double& largest = step % 40 == 0 ? reinitialising : ordinary;
        largest = std::max(largest, largestPressureStep(s));
    }
    std::printf("pore pressure per step in the column: reinitialising %.3g Pa, ordinary %.3g Pa "
                "(1 %% of the base's effective stress: %.3g Pa)\n",
                reinitialising, ordinary, 0.01 * base);
    EXPECT_LT(reinitialising, ordinary + 0.01 * base);
}

double maxSpeedAfter(Scene<2>& s, int steps) {
    for (int k = 0; k < steps; ++k) s.advance(1.0);
    return atRestErrors(s).speed;
}

TEST(Mixture, DragTimeStepLimitKeepsLowConductivityStable) {
    const std::string drag = "{type: Darcy, hydraulicConductivity: 1.0e-6}";
    Case limited(saturatedColumn("dragLimited", drag, "dragNumber: 1"));
    Scene<2> s(limited);
    const double dt = s.estimatedTimeStep();
    const double stable = maxSpeedAfter(s, 300);
    std::printf("k = 1e-6 m/s: estimated dt %.3g s; with dragNumber 1 max speed %.3g m/s after "
                "300 steps\n",
                dt, stable);
    EXPECT_LT(dt, 1e-6) << "the drag limit did not bound the step";
    EXPECT_LT(stable, 1e-3);
    Case past(saturatedColumn("dragPastLimit", drag, "dragNumber: 8"));
    Scene<2> u(past);
    double unstable = 0;
    try {
        unstable = maxSpeedAfter(u, 300);
    } catch (const RunError&) {
        unstable = std::numeric_limits<double>::infinity();
    }
    std::printf("dragNumber 8: max speed %.3g m/s after 300 steps (or the run stopped)\n",
                unstable);
    EXPECT_GT(unstable, 1.0);
}

TEST(Mixture, HighConductivityStaysAtRest) {
    Case c(saturatedColumn("dragHighK", "{type: Darcy, hydraulicConductivity: 1.0e-2}", ""));
    Scene<2> s(c);
    EXPECT_LT(maxSpeedAfter(s, 300), 1e-3);
}

} // namespace
