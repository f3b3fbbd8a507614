// Cell-list neighbour search against brute force, 2D and 3D, with and without periodic axes;
// the sort keeps every field attached to its particle.

#include "core/CellList.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace tfsph;

namespace {

template <int D> void compareWithBruteForce(std::array<bool, D> periodic) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Constant(1.0);
    const double radius = 0.13;
    Grid<D> grid(lo, hi, radius, periodic);
    ParticleSet<D> set("p");
    std::vector<Vec<D>> pts(D == 2 ? 800 : 2000);
    for (auto& p : pts)
        for (int d = 0; d < D; ++d) p[d] = u(rng);
    set.append(pts, 0);
    auto& tag = set.addScalar("tag");
    for (std::size_t i = 0; i < set.size(); ++i) tag[i] = static_cast<double>(set.id()[i]);
    CellList<D> cells;
    cells.build(grid, set);
    const auto& x = set.position();
    for (std::size_t i = 0; i < set.size(); ++i) EXPECT_EQ(set.scalar("tag")[i], set.id()[i]);
    for (std::size_t i = 0; i < set.size(); i += 7) {
        std::multiset<Index> found, expected;
        cells.forCandidates(x[i], x.data(), [&](std::size_t j, const Vec<D>& dx, double r2) {
            EXPECT_NEAR(r2, dx.squaredNorm(), 1e-15);
            if (r2 < radius * radius) found.insert(set.id()[j]);
        });
        for (std::size_t j = 0; j < set.size(); ++j) {
            Vec<D> dx = x[i] - x[j];
            for (int d = 0; d < D; ++d)
                if (periodic[d]) dx[d] -= std::round(dx[d]);
            if (dx.squaredNorm() < radius * radius) expected.insert(set.id()[j]);
        }
        EXPECT_EQ(found, expected) << "particle " << i;
    }
}

TEST(CellList, MatchesBruteForce2D) {
    compareWithBruteForce<2>({false, false});
}
TEST(CellList, MatchesBruteForce2DPeriodicX) {
    compareWithBruteForce<2>({true, false});
}
TEST(CellList, MatchesBruteForce2DPeriodicXY) {
    compareWithBruteForce<2>({true, true});
}
TEST(CellList, MatchesBruteForce3D) {
    compareWithBruteForce<3>({false, false, false});
}
TEST(CellList, MatchesBruteForce3DPeriodicXZ) {
    compareWithBruteForce<3>({true, false, true});
}

TEST(CellList, SortingPutsNeighboursNearInMemory) {
    Grid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, {false, false});
    ParticleSet<2> set("p");
    std::vector<Vec<2>> pts;
    for (int k = 0; k < 400; ++k)
        pts.push_back(Vec<2>((k * 37 % 400) / 400.0, (k * 91 % 400) / 400.0));
    set.append(pts, 0);
    CellList<2> cells;
    cells.build(grid, set);
    std::size_t prev = 0;
    for (const auto& p : set.position()) {
        std::size_t c = grid.cellOf(p);
        EXPECT_GE(c, prev);
        prev = c;
    }
}

TEST(ParticleSet, AppendRemoveAndNamedFields) {
    ParticleSet<2> set("water");
    set.append({Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(2, 0)}, 10);
    auto& rho = set.addScalar("density", 1000.0);
    rho[1] = 5.0;
    set.remove({0, 1, 0});
    ASSERT_EQ(set.size(), 2u);
    EXPECT_EQ(set.id()[1], 12);
    EXPECT_EQ(set.scalar("density")[0], 1000.0);
    EXPECT_EQ(set.position()[1], Vec<2>(2, 0));
    set.append({Vec<2>(3, 0)}, 13);
    EXPECT_EQ(set.size(), 3u);
    EXPECT_EQ(set.scalar("density")[2], 0.0);
    EXPECT_THROW(set.scalar("nope"), RunError);
}

} // namespace
