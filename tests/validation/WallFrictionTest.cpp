// Coulomb friction of the soil on a wall set (boundaryCondition wallFriction: Coulomb; issue 12).
// A block of soil, 0.1 m x 0.04 m (dx = 5 mm), on a floor that is periodic along x, under
// gravity tilted by theta from the floor's normal; no artificial viscosity against the wall.
// Reference: a rigid block on an incline, whose centre of mass accelerates along the floor at
// g (sin theta - mu cos theta) when tan(theta) > mu (mu = tan(delta), the wall friction angle)
// and stays at rest otherwise.
// Metric: the mean acceleration of the block's centre of mass over 0.1-0.3 s (after the waves of
// the sudden loading have spread).
// - Sliding: a Drucker-Prager block (friction angle 40 deg, so it slides on the wall rather than
//   shearing inside) at theta = 30 deg, delta = 20 deg: within 5 % of 1.81 m/s^2 (measured
//   -2.2 %; with wall normals towards the soil, which tilt at the block's free ends, -10 %).
// - Frictionless (delta = 0): within 2 % of g sin theta = 4.90 m/s^2 (measured -0.13 %): the
//   contact's pairs carry no shear, not even the soil particle's own, which a smooth wall's
//   symmetric sum would pass on (the earlier smooth wall held the block).
// - A layer one particle thick thrown along a level floor: decelerates at mu g (measured
//   -0.26 %) and stops.
// - Held: an elastic block at theta = 10 deg, delta = 20 deg: its speed along the floor at 0.3 s
//   below 1 % of what it would reach without friction (g sin theta t = 0.51 m/s).
// - Dropped without gravity onto the floor at 0.1 m/s (the contact's normal part), restitution e
//   = the speed it leaves at over the impact's, at 0.1 s: a layer one particle thick, which
//   carries no waves, leaves an undamped contact at its impact speed (e = 1 within 1 %, measured
//   1.000); the wall's dashpot normalDamping zeta takes energy on the rebound, e = 0.86, 0.74,
//   0.58 at zeta = 0.25, 0.5, 1 (decreasing, e(1) below 0.65), and none on the approach: the
//   impact goes as deep as the undamped one (within 1 %), so that a slow settling is not held.
// The default frictionAngle, the soil's own, gives the explicit angle's run bit for bit.

#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "ThreadSupport.h"

#include <cmath>
#include <vector>

using namespace tfsph;

namespace {

constexpr double kG = 9.81, kDelta = 20.0;

std::string blockCase(const std::string& name, double theta, const std::string& law,
                      const std::string& friction, double height = 0.04, double g = kG) {
    const std::string dir = test::scratchDir(name);
    const double t = theta * M_PI / 180.0;
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 0.3\nwriteInterval: 0.3\n");
    test::writeFile(dir, "system/sphSchemes",
                    "phases:\n  soil:\n    artificialViscosity: {type: Monaghan, alpha: 0.1, "
                    "walls: false}\n");
    test::writeFile(dir, "constant/phaseProperties",
                    fmt::format("gravity: [{}, {}]\nphases:\n  soil:\n    material: elastoPlastic\n"
                                "    rho0: 2000\n    law: {}\n",
                                g * std::sin(t), -g * std::cos(t), law));
    test::writeFile(dir, "constant/geometry",
                    fmt::format("dimension: 2\nparticleSpacing: 0.005\n"
                                "domain: {{min: [0, -0.03], max: [0.4, 0.1]}}\n"
                                "blocks:\n  - {{name: block, phase: soil, shape: box, min: [0.1, "
                                "0], max: [0.2, {}]}}\n"
                                "walls:\n  - {{name: floor, shape: box, min: [0, -0.02], max: "
                                "[0.4, 0]}}\n",
                                height));
    test::writeFile(
        dir, "constant/boundaryConditions",
        fmt::format("periodic: [x]\nfloor: {{type: dynamic, noSlip: false, wallFriction: {}}}\n",
                    friction));
    return dir;
}

const std::string kElastic = "{type: linearElastic, E: 5.0e6, nu: 0.3}";
const std::string kSoil =
    "{type: DruckerPragerNonAssociated, E: 5.0e6, nu: 0.3, frictionAngle: 40}";
const std::string kCoulomb = fmt::format("{{type: Coulomb, frictionAngle: {}}}", kDelta);

struct Slide {
    double v1, v3;           ///< the centre of mass's speed along the floor at 0.1 s and the end
    test::FieldsById fields; ///< the soil at the end
};

Slide slide(const std::string& dir, double end = 0.3) {
    Case c(dir);
    Scene<2> s(c);
    auto meanVx = [&] {
        double sum = 0;
        for (const auto& v : s.phase().vector("velocity")) sum += v[0];
        return sum / s.phase().size();
    };
    Slide out{};
    double t = 0;
    while (t < 0.1) t += s.advance(0.1 - t);
    out.v1 = meanVx();
    while (t < end) t += s.advance(end - t);
    out.v3 = meanVx();
    out.fields = test::fieldsById(s.phase());
    return out;
}

TEST(WallFriction, BlockSlidesDownAnInclineAgainstCoulombFriction) {
    const double theta = 30.0 * M_PI / 180.0, mu = std::tan(kDelta * M_PI / 180.0);
    const double ref = kG * (std::sin(theta) - mu * std::cos(theta));
    const Slide r = slide(blockCase("frictionSlides", 30.0, kSoil, kCoulomb));
    const double a = (r.v3 - r.v1) / 0.2;
    std::printf(
        "theta 30 deg: v %.4g, %.4g m/s at 0.1, 0.3 s; a = %.4f m/s^2, reference %.4f (%+.2f %%)\n",
        r.v1, r.v3, a, ref, 100 * (a / ref - 1));
    EXPECT_NEAR(a, ref, 0.05 * ref);
}

TEST(WallFriction, FrictionlessWallLetsTheBlockSlideFreely) {
    const double theta = 30.0 * M_PI / 180.0, ref = kG * std::sin(theta);
    const Slide r =
        slide(blockCase("frictionless", 30.0, kSoil, "{type: Coulomb, frictionAngle: 0}"));
    const double a = (r.v3 - r.v1) / 0.2;
    std::printf("theta 30 deg, delta 0: a = %.4f m/s^2, g sin theta %.4f (%+.2f %%)\n", a, ref,
                100 * (a / ref - 1));
    EXPECT_NEAR(a, ref, 0.02 * ref);
}

TEST(WallFriction, BlockHeldBelowTheFrictionAngle) {
    const Slide r = slide(blockCase("frictionHolds", 10.0, kElastic, kCoulomb));
    const double free = kG * std::sin(10.0 * M_PI / 180.0) * 0.3;
    std::printf("theta 10 deg: v = %.3g m/s at 0.1 s, %.3g m/s at 0.3 s (frictionless %.3f)\n",
                r.v1, r.v3, free);
    EXPECT_LT(std::abs(r.v3), 0.01 * free);
}

TEST(WallFriction, ALayerOneParticleThickStopsAtMuG) {
    // A single row of particles, thrown along a level floor at v0: its own stress carries little
    // shear, so only a contact held by the row's weight stops it as a block (the earlier contact,
    // a bound on each pair's shear stress, slowed it at 2.36 m/s^2, 34 % short). Reference: a block
    // sliding on a level floor, v = v0 - mu g t until it stops at v0 / (mu g) = 0.084 s. Metric:
    // the mean deceleration over 0-0.05 s within 5 % of mu g, and at 0.15 s at rest (below 1 % of
    // v0).
    const double mu = std::tan(kDelta * M_PI / 180.0), v0 = 0.3;
    Case c(blockCase("frictionLayer", 0.0, kSoil, kCoulomb, 0.005));
    Scene<2> s(c);
    auto& v = s.phase().vector("velocity");
    ASSERT_EQ(v.size(), 20u);
    for (auto& vi : v) vi[0] = v0;
    auto meanVx = [&] {
        double sum = 0;
        for (const auto& vi : v) sum += vi[0];
        return sum / v.size();
    };
    auto runTo = [&](double end) {
        for (double t = s.time(); t < end;) t += s.advance(end - t);
    };
    runTo(0.05);
    const double a = (v0 - meanVx()) / 0.05;
    runTo(0.15);
    const double rest = std::abs(meanVx());
    std::printf("layer: deceleration %.4f m/s^2 over 0-0.05 s, mu g %.4f (%+.2f %%); %.2g m/s at "
                "0.15 s\n",
                a, mu * kG, 100 * (a / (mu * kG) - 1), rest);
    EXPECT_NEAR(a, mu * kG, 0.05 * mu * kG);
    EXPECT_LT(rest, 0.01 * v0);
}

struct Impact {
    double restitution; ///< the speed it leaves at over the impact's
    double penetration; ///< the mean position's deepest fall below its start [m]
};

/// Soil `law`, `height` thick, that meets the floor at 0.1 m/s without gravity: its mean velocity
/// off the floor at 0.1 s (out of the walls' reach) over the impact's, and how deep it went.
Impact impact(const std::string& name, const std::string& law, double height, double zeta) {
    const double v0 = 0.1;
    Case c(blockCase(
        name, 0.0, law,
        fmt::format("{{type: Coulomb, frictionAngle: {}, normalDamping: {}}}", kDelta, zeta),
        height, 0.0));
    Scene<2> s(c);
    auto& v = s.phase().vector("velocity");
    for (auto& vi : v) vi[1] = -v0;
    auto mean = [](const auto& field) {
        double sum = 0;
        for (const auto& f : field) sum += f[1];
        return sum / field.size();
    };
    const double y0 = mean(s.phase().position());
    double lowest = y0;
    for (double t = 0; t < 0.1;) {
        t += s.advance(0.1 - t);
        lowest = std::min(lowest, mean(s.phase().position()));
    }
    return {mean(v) / v0, y0 - lowest};
}

TEST(WallFriction, NormalDampingMakesTheContactInelastic) {
    std::vector<Impact> e;
    for (double zeta : {0.0, 0.25, 0.5, 1.0}) {
        e.push_back(impact(fmt::format("restitution{}", zeta), kSoil, 0.005, zeta));
        std::printf("layer: normalDamping %.2f: restitution %.3f, penetration %.4g m\n", zeta,
                    e.back().restitution, e.back().penetration);
    }
    EXPECT_NEAR(e[0].restitution, 1.0, 0.01);
    for (std::size_t k = 1; k < e.size(); ++k) {
        EXPECT_LT(e[k].restitution, e[k - 1].restitution);
        EXPECT_NEAR(e[k].penetration, e[0].penetration, 0.01 * e[0].penetration);
    }
    EXPECT_LT(e[3].restitution, 0.65);
}

TEST(WallFriction, DefaultAngleIsTheSoilsOwn) {
    const std::string dp = fmt::format(
        "{{type: DruckerPragerNonAssociated, E: 5.0e6, nu: 0.3, frictionAngle: {}}}", kDelta);
    const Slide own = slide(blockCase("frictionOwn", 30.0, dp, "{type: Coulomb}"), 0.12);
    const Slide given = slide(blockCase("frictionGiven", 30.0, dp, kCoulomb), 0.12);
    test::expectBitwiseEqual(own.fields, given.fields);
}

TEST(WallFriction, ElasticSoilWithoutAnAngleIsRefused) {
    const std::string dir = blockCase("frictionNoAngle", 30.0, kElastic, "{type: Coulomb}");
    try {
        Case c(dir);
        Scene<2> s(c);
        s.advance(1e-3);
        FAIL() << "expected an error";
    } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("floor"), std::string::npos) << what;
        EXPECT_NE(what.find("frictionAngle"), std::string::npos) << what;
    }
}

} // namespace
