// The overflow boundary condition, through the boundaries' before-step hook: a falling column
// drains through the plane of its overflow wall (test::drainingColumn). Every particle beyond
// the plane is removed before each step (none reaches the domain's bottom, where the run would
// stop), the count and mass removed are kept, and the water's mass balance closes: the mass at
// the start minus the mass removed is the mass left, to round-off. Restart and thread-count
// determinism with particles removed are in RestartTest.cpp and DeterminismTest.cpp.

#include "boundaries/Overflow.h"
#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <limits>
#include <numeric>

using namespace tfsph;

namespace {

double totalMass(const ParticleSet<2>& set) {
    const auto& m = set.scalar("mass");
    return std::accumulate(m.begin(), m.end(), 0.0);
}

} // namespace

TEST(Overflow, RemovesWhatCrossesItsPlaneAndBalancesTheMass) {
    Case c(test::drainingColumn("overflowBalance"));
    Scene<2> s(c);
    const auto& overflow = dynamic_cast<const Overflow&>(s.condition(0));
    const std::size_t n0 = s.phase().size();
    const double m0 = totalMass(s.phase());
    bool removedMidway = false;
    for (int step = 0; step < 80; ++step) {
        const std::size_t before = s.phase().size();
        s.advance(std::numeric_limits<double>::infinity());
        // Removed at the start of the step: what remains lay above the plane then, and moved
        // at most one step since.
        for (const auto& x : s.phase().position())
            EXPECT_GT(x[1], 0.02 - 0.01) << "a particle beyond the overflow at step " << step;
        removedMidway = removedMidway || (s.phase().size() < before && s.phase().size() > 0);
    }
    ASSERT_EQ(overflow.removedCount().size(), 1u);
    const long removed = overflow.removedCount()[0];
    EXPECT_TRUE(removedMidway) << "particles must leave over several steps";
    EXPECT_GT(removed, 60);
    EXPECT_EQ(static_cast<std::size_t>(removed) + s.phase().size(), n0);
    // Reference: mass conservation, M(0) - M_removed = M(t). Tolerance: round-off of the sums.
    EXPECT_NEAR(m0 - overflow.removedMass()[0], totalMass(s.phase()), 1e-12 * m0);
    EXPECT_GT(overflow.removedMass()[0], 0.3 * m0);
}

TEST(Overflow, TheSceneReportStatesItsPlanes) {
    Case c(test::drainingColumn("overflowReport"));
    Scene<2> s(c);
    bool found = false;
    for (const auto& line : s.describe())
        found = found || line.find("outlet (overflow): removes the particles beyond "
                                   "x.(0, -1) > -0.02 m") != std::string::npos;
    EXPECT_TRUE(found);
}
