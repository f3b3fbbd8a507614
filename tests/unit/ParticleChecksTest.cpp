// The particle checks of every solver: the lowest-index bad particle is reported with its id, set,
// position and the field at fault (any scalar or vector field), an escape names the domain, a
// density collapse the limit; a periodic axis is no escape; removal drops exactly the escaped.

#include "solvers/ParticleChecks.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tfsph;

namespace {

struct Fixture {
    Grid<2> grid{Vec<2>(0, 0), Vec<2>(1, 1), 0.1, {true, false}};
    ParticleSet<2> set{"water"};
    Fixture() {
        set.append({Vec<2>(0.1, 0.1), Vec<2>(0.5, 0.5), Vec<2>(0.9, 0.9), Vec<2>(0.2, 0.8)}, 10);
        set.addScalar("density", 1000.0);
        set.addVector("stressRate");
    }
    std::string check(double minDensity = 500.0) const {
        try {
            checkSet(set, "phase", grid, minDensity);
        } catch (const RunError& e) {
            return e.what();
        }
        return "";
    }
};

TEST(ParticleChecks, HealthySetPasses) {
    Fixture f;
    f.set.position()[0][0] = -0.5; // outside along the periodic x axis: not an escape
    EXPECT_EQ(f.check(), "");
}

TEST(ParticleChecks, NonFiniteFieldIsNamedAtTheLowestIndex) {
    Fixture f;
    f.set.vector("stressRate")[2] = Vec<2>(1.0, std::nan(""));
    f.set.scalar("mass")[3] = INFINITY;
    const auto m = f.check();
    EXPECT_NE(m.find("particle id 12 of phase 'water' at (0.9, 0.9): field 'stressRate' is not "
                     "finite (1, nan)"),
              std::string::npos)
        << m;
}

TEST(ParticleChecks, EscapeNamesTheDomainAndTheRemedy) {
    Fixture f;
    f.set.position()[1][1] = 1.25;
    const auto m = f.check();
    EXPECT_NE(m.find("particle id 11 of phase 'water' at (0.5, 1.25): left the domain (0, 0) - "
                     "(1, 1)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("diagnosis.escapedParticles: remove"), std::string::npos) << m;
}

TEST(ParticleChecks, DensityCollapseNamesTheLimit) {
    Fixture f;
    f.set.scalar("density")[3] = 420.0;
    const auto m = f.check(500.0);
    EXPECT_NE(m.find("particle id 13 of phase 'water' at (0.2, 0.8): field 'density' collapsed "
                     "to 420 kg/m^3, below 500 kg/m^3"),
              std::string::npos)
        << m;
}

TEST(ParticleChecks, RemovalDropsOnlyEscapedFiniteParticles) {
    Fixture f;
    f.set.position()[0][1] = -0.01;
    f.set.position()[2][1] = 2.0;
    f.set.position()[3][1] = std::nan(""); // not removed: checkSet must report it
    EXPECT_EQ(removeEscaped(f.set, "phase", f.grid), 2u);
    EXPECT_EQ(f.set.id(), (std::vector<Index>{11, 13}));
    EXPECT_NE(f.check().find("field 'position' is not finite"), std::string::npos);
}

TEST(ParticleChecks, LargestMagnitudeOfScalarOrVector) {
    Fixture f;
    f.set.vector("stressRate")[2] = Vec<2>(3, 4);
    f.set.scalar("density")[1] = -2000;
    EXPECT_NE(largestMagnitude(f.set, "stressRate", "phase")
                  .find("id 12 of phase 'water' at (0.9, "
                        "0.9) has the largest "
                        "|stressRate| = 5"),
              std::string::npos);
    EXPECT_NE(largestMagnitude(f.set, "density", "phase").find("id 11"), std::string::npos);
}

} // namespace
