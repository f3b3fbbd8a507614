// Where the mixture's methods fail (issue 10, stability):
//
// Reinitialisation of phi_l (paper Fig. 3): a soil column collapses under water; at the water
// particles the band where the solid fraction 1 - phi_l lies between 10 % and 90 % of phi_s0
// is the mixture's edge, its width in dx the band's area over the soil's perimeter; 0.15 s
// without reinitialisation (Eq. 24 only) and with phi_l from Eq. 23 every 40 steps, and how far
// the carried phi_l drifts from Eq. 23. Both runs must keep the edge within 1.5 times its start
// width, and the drift below 0.01 (with) and 0.02 (without).
//
// The pore-pressure force (Eqs. 19-21): the saturated column at rest with its water particles
// jittered by 0.1 dx: the naive absolute form -phi_i sum V_a p_a grad W adds the spurious
// p sum V_a grad W of the disordered particles, the relative form (p_a - p'_i) does not; the
// noise of the soil's acceleration with the naive form must be at least 5 times that with the
// relative one.

#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace tfsph;

namespace {

constexpr double kDx = 0.005, kPhi = 0.6;

void writeMixture(const std::string& dir, const std::string& schemes, const std::string& form,
                  const std::string& blocks, const std::string& domainMax,
                  const std::string& tankMax) {
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 1\nwriteInterval: 1\n");
    test::writeFile(dir, "system/sphSchemes",
                    fmt::format("phases:\n  water:\n    artificialViscosity: {{type: Monaghan, "
                                "alpha: 0.1}}\ninteractions:\n  mixture: {{{}}}\n",
                                schemes));
    test::writeFile(
        dir, "constant/phaseProperties",
        fmt::format("gravity: [0, -9.81]\nphases:\n"
                    "  water:\n    material: weaklyCompressible\n    rho0: 1000\n    c0: 20\n"
                    "  soil:\n    material: elastoPlastic\n    rho0: 1620\n    phi0: {}\n"
                    "    law: {{type: DruckerPragerNonAssociated, E: 1.0e6, nu: 0.3, "
                    "frictionAngle: 20}}\n"
                    "interactions:\n  mixture:\n    type: twoFluidMixture\n"
                    "    phases: [water, soil]\n    porePressure: {}\n",
                    kPhi, form));
    test::writeFile(dir, "constant/geometry",
                    fmt::format("dimension: 2\nparticleSpacing: {}\ndomain: {{min: [-0.03, "
                                "-0.03], max: {}}}\nblocks:\n{}walls:\n  - {{name: tank, shape: "
                                "tank, min: [0, 0], max: {}, open: [yMax]}}\n",
                                kDx, domainMax, blocks, tankMax));
    test::writeFile(dir, "constant/boundaryConditions", "tank: {type: dynamic}\n");
}

/// The mixture's edge at the water, in dx: the area of the band where the solid fraction
/// 1 - phi_l lies between 10 % and 90 % of phi_s0 over the soil's perimeter (its cells of 2 dx
/// that border an empty one).
double edgeWidth(const Scene<2>& s) {
    std::set<std::pair<long, long>> soil;
    for (const auto& x : s.phase(1).position())
        soil.insert({std::lround(x[0] / (2 * kDx) - 0.5), std::lround(x[1] / (2 * kDx) - 0.5)});
    long surface = 0;
    for (const auto& [i, j] : soil)
        if (!soil.count({i + 1, j}) || (i > 0 && !soil.count({i - 1, j})) ||
            !soil.count({i, j + 1}) || (j > 0 && !soil.count({i, j - 1})))
            ++surface;
    long band = 0;
    for (double phi : s.phase(0).scalar("liquidFraction")) {
        const double solid = (1.0 - phi) / kPhi;
        if (solid > 0.1 && solid < 0.9) ++band;
    }
    return static_cast<double>(band) * kDx / (static_cast<double>(surface) * 2 * kDx);
}

/// The mean |phi_l - phi_l of Eq. 23| over the water: how far the phi_l the water carries has
/// drifted from the soil's solid volume around it (Eq. 23 normalised, the default, summed here
/// directly, WendlandC2: the solid volume over max(the soil's volume sum, S_ref), S_ref the
/// smallest kernel sum of the square lattice over offsets in steps of dx/16).
double liquidFractionDrift(Scene<2>& s) {
    const double h = s.h(), dx = s.dx(), sigma = 7.0 / (4.0 * M_PI * h * h);
    auto kernel = [&](const Vec<2>& r) {
        const double q = r.norm() / h;
        const double a = 1.0 - 0.5 * q;
        return q < 2.0 ? sigma * a * a * a * a * (2.0 * q + 1.0) : 0.0;
    };
    double reference = std::numeric_limits<double>::infinity();
    for (int ox = 0; ox <= 8; ++ox)
        for (int oy = 0; oy <= 8; ++oy) {
            double sum = 0;
            for (int i = -5; i <= 5; ++i)
                for (int j = -5; j <= 5; ++j)
                    sum += dx * dx * kernel(Vec<2>((i - ox / 16.0) * dx, (j - oy / 16.0) * dx));
            reference = std::min(reference, sum);
        }
    std::vector<const ParticleSet<2>*> solids{&s.phase(1)};
    for (const auto& w : s.walls()) solids.push_back(&w);
    const auto& water = s.phase(0);
    double sum = 0;
    for (std::size_t a = 0; a < water.size(); ++a) {
        double solidVolume = 0, soilVolume = 0;
        for (const auto* set : solids)
            for (std::size_t j = 0; j < set->size(); ++j) {
                const double w = set->scalar("mass")[j] / set->scalar("density")[j] *
                                 kernel(water.position()[a] - set->position()[j]);
                solidVolume += w * set->scalar("solidFraction")[j];
                soilVolume += w;
            }
        const double phiL = 1.0 - solidVolume / std::max(soilVolume, reference);
        sum += std::abs(water.scalar("liquidFraction")[a] - phiL);
    }
    return sum / static_cast<double>(water.size());
}

struct Edge {
    double start, end, drift;
};

Edge collapseEdge(const std::string& name, int reinitialiseEvery) {
    const std::string dir = test::scratchDir(name);
    writeMixture(dir, fmt::format("volumeFractionReinitialisation: {}", reinitialiseEvery),
                 "relative",
                 "  - {name: water, phase: water, shape: box, min: [0, 0], max: [0.4, 0.2]}\n"
                 "  - {name: column, phase: soil, shape: box, min: [0, 0], max: [0.08, 0.12]}\n",
                 "[0.43, 0.3]", "[0.4, 0.25]");
    Case c(dir);
    Scene<2> s(c);
    Edge e{edgeWidth(s), 0, 0};
    for (double t = 0.05; t < 0.151; t += 0.05) {
        while (s.time() < t - 1e-12) s.advance(t - s.time());
        std::printf("  reinitialisation every %d steps: t = %.2f s, edge %.2f dx\n",
                    reinitialiseEvery, s.time(), edgeWidth(s));
    }
    e.end = edgeWidth(s);
    e.drift = liquidFractionDrift(s);
    return e;
}

// Measured (dx 5 mm): the edge stays 2.1-2.2 dx wide in both runs, and phi_l carried by Eq. 24
// alone drifts from the normalised Eq. 23 by 8.5e-5 on average in 0.15 s, 7.4e-5 with the
// reinitialisation (it regrows within the 40 steps, most near the floor; the paper's sum:
// 8.5e-5 and 7.2e-7): Eq. 24 is Eq. 23's time derivative (Terms.NormalisedVolumeFraction-
// RateIsTheTimeDerivativeOfEq23) and no diffusion acts on phi_l, unlike the delta-SPH on phi of
// the authors' code, which is what widens the edge of the paper's Fig. 3. The bounds catch a wrong
// rate (a sign or a missing term drifts by order phi_s0 in this time).
TEST(MixtureStability, ReinitialisationKeepsTheMixturesEdgeSharp) {
    const Edge with = collapseEdge("edgeReinitialised", 40);
    const Edge without = collapseEdge("edgeNotReinitialised", 0);
    std::printf(
        "mixture's edge in a submerged collapse, 0.15 s: %.2f dx (start %.2f dx) with phi_l "
        "by Eq. 23 every 40 steps, %.2f dx without; mean |phi_l - Eq. 23| %.2g with, %.2g "
        "without\n",
        with.end, with.start, without.end, with.drift, without.drift);
    EXPECT_LE(with.end, 1.5 * with.start);
    EXPECT_LE(without.end, 1.5 * with.start);
    EXPECT_LE(with.drift, 0.01);
    EXPECT_LE(without.drift, 0.02);
}

/// The saturated column with its water particles jittered by 0.1 dx: the root mean square of
/// the soil's acceleration about its mean, at rest (no drag acts, the stress is the geostatic
/// one): the force of the disordered water alone.
double jitteredColumnNoise(const std::string& form) {
    const std::string dir = test::scratchDir("jittered_" + form);
    writeMixture(dir, "", form,
                 "  - {name: water, phase: water, shape: box, min: [0, 0], max: [0.1, 0.2]}\n"
                 "  - {name: bed, phase: soil, shape: box, min: [0, 0], max: [0.1, 0.1], "
                 "geostatic: {K0: 0.658}}\n",
                 "[0.13, 0.28]", "[0.1, 0.25]");
    Case c(dir);
    Scene<2> s(c);
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-0.1 * kDx, 0.1 * kDx);
    for (auto& x : s.phase(0).position()) x += Vec<2>(u(gen), u(gen));
    s.invalidateNeighbourLists();
    s.computeRates();
    const auto& acc = s.phase(1).vector("acceleration");
    Vec<2> mean = Vec<2>::Zero();
    for (const auto& a : acc) mean += a;
    mean /= static_cast<double>(acc.size());
    double sum = 0;
    for (const auto& a : acc) sum += (a - mean).squaredNorm();
    return std::sqrt(sum / static_cast<double>(acc.size()));
}

TEST(MixtureStability, RelativePorePressureRemovesTheSpuriousForceOfDisorder) {
    const double relative = jitteredColumnNoise("relative");
    const double absolute = jitteredColumnNoise("absolute");
    std::printf("saturated column, water jittered by 0.1 dx: rms of the soil's acceleration about "
                "its mean %.3g m/s^2 with the relative form (Eq. 21), %.3g m/s^2 with the "
                "absolute one (Eq. 19, p' = 0)\n",
                relative, absolute);
    EXPECT_GE(absolute, 5.0 * relative);
}

} // namespace

TEST(MixtureStability, TheSceneReportStatesTheDragsSlipAndRefusesAnUnknownOne) {
    auto report = [](const std::string& dir) {
        Case c(dir);
        Scene<2> s(c);
        std::string all;
        for (const auto& line : s.describe()) all += line + "\n";
        return all;
    };
    const std::string dir = test::symmetricColumn("dragSlipReport", "mixture", false);
    EXPECT_NE(report(dir).find("drag (Eq. 4) on the two particles' interpolated slips"),
              std::string::npos);
    test::setKey(dir, "system/sphSchemes", "interactions.mixture.dragSlip", "pairwise");
    EXPECT_NE(report(dir).find("drag (Eq. 4) on each pair's v_a - v_i"), std::string::npos);
    test::setKey(dir, "system/sphSchemes", "interactions.mixture.dragSlip", "smoothed");
    try {
        report(dir);
        FAIL() << "dragSlip: smoothed must be refused";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("dragSlip"), std::string::npos) << what;
        EXPECT_NE(what.find("interpolated"), std::string::npos) << what;
        EXPECT_NE(what.find("sphSchemes"), std::string::npos) << what;
    }
}
