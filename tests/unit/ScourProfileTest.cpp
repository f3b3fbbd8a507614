// The soil surface and the scour measures of tfsphScourProfile (io/ScourProfile.h) on beds of
// lattice particles with a crater and a dune cut to known sizes. Reference: the sizes cut.
// Tolerance: a column width (the profile's resolution) for positions and widths, exact for
// depths on the lattice.

#include "io/ScourProfile.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tfsph;

namespace {

constexpr double kDx = 0.01;

/// A 2D bed x in [x0, x1), y in [0, 0.1) with its top lowered by `crater(x)` and raised by
/// `dune(x)` (whole particles).
template <class F, class G>
std::vector<std::array<double, 3>> bed(double x0, double x1, F crater, G dune) {
    std::vector<std::array<double, 3>> out;
    for (double x = x0 + 0.5 * kDx; x < x1; x += kDx) {
        const double top = 0.1 - crater(x) + dune(x);
        for (double y = 0.5 * kDx; y + 0.5 * kDx <= top + 1e-9; y += kDx) out.push_back({x, y, 0});
    }
    return out;
}

auto none = [](double) { return 0.0; };

} // namespace

TEST(ScourProfile, FlatBedHasItsTopAndNoScour) {
    const auto flat = bed(0.0, 0.5, none, none);
    const SurfaceProfile p = soilSurface(flat, 2, {0, 0}, 0.0, 0.5, 2 * kDx, kDx, 0.0);
    ASSERT_EQ(p.height.size(), 25u);
    for (double h : p.height) EXPECT_NEAR(h, 0.1, 1e-12);
    const ScourMeasures m = measureScour(p, p, 0.25);
    EXPECT_EQ(m.maxDepth, 0.0);
    EXPECT_EQ(m.width, 0.0);
    EXPECT_EQ(m.crestHeight, 0.0);
}

TEST(ScourProfile, CraterAndDuneOfKnownSize) {
    // A crater 0.03 m deep at x = 0.25, sides falling 1 to 2 (0.12 m wide at the top), and a
    // dune 0.02 m high over x in [0.35, 0.40).
    auto crater = [](double x) { return std::max(0.0, 0.03 * (1.0 - std::abs(x - 0.25) / 0.06)); };
    auto dune = [](double x) { return x > 0.35 && x < 0.40 ? 0.02 : 0.0; };
    const auto flat = bed(0.0, 0.5, none, none);
    const auto scoured = bed(0.0, 0.5, crater, dune);
    const double column = kDx;
    const SurfaceProfile p0 = soilSurface(flat, 2, {0, 0}, 0.0, 0.5, column, kDx, 0.0);
    const SurfaceProfile p1 = soilSurface(scoured, 2, {0, 0}, 0.0, 0.5, column, kDx, 0.0);
    const ScourMeasures m = measureScour(p0, p1, 0.25);
    EXPECT_NEAR(m.maxDepth, 0.03, 1e-9);
    EXPECT_NEAR(m.maxDepthAt, 0.25, column);
    EXPECT_NEAR(m.axisDepth, 0.03, 1e-9);
    EXPECT_NEAR(m.width, 0.12, 2 * column);
    EXPECT_NEAR(m.crestHeight, 0.02, 1e-9);
    EXPECT_NEAR(m.crestAt, 0.375, column);
}

TEST(ScourProfile, HalfCraterAtAMirrorIsTakenAsSymmetric) {
    auto crater = [](double x) { return std::max(0.0, 0.03 * (1.0 - x / 0.06)); };
    const auto flat = bed(0.0, 0.3, none, none);
    const auto scoured = bed(0.0, 0.3, crater, none);
    const SurfaceProfile p0 = soilSurface(flat, 2, {0, 0}, 0.0, 0.3, kDx, kDx, 0.0);
    const SurfaceProfile p1 = soilSurface(scoured, 2, {0, 0}, 0.0, 0.3, kDx, kDx, 0.0);
    const ScourMeasures m = measureScour(p0, p1, 0.0);
    EXPECT_NEAR(m.maxDepth, 0.03, 0.01);
    EXPECT_NEAR(m.width, 0.12, 2 * kDx);
}

TEST(ScourProfile, ScouredToTheBottomTakesTheBottom) {
    auto crater = [](double x) { return x > 0.2 && x < 0.3 ? 0.1 : 0.0; };
    const auto scoured = bed(0.0, 0.5, crater, none);
    const SurfaceProfile p0 =
        soilSurface(bed(0.0, 0.5, none, none), 2, {0, 0}, 0.0, 0.5, kDx, kDx, 0.0);
    const SurfaceProfile p1 = soilSurface(scoured, 2, {0, 0}, 0.0, 0.5, kDx, kDx, 0.0);
    EXPECT_NEAR(measureScour(p0, p1, 0.25).maxDepth, 0.1, 1e-9);
}

TEST(ScourProfile, GrainsSuspendedAboveTheBedAreNotItsSurface) {
    // Over a crater 0.03 m deep at x = 0.25 and a column scoured to the bottom at x = 0.1, grains
    // lifted into the jet: 1.5 dx clear of the bed (suspended) in every column but one, and one
    // resting on the bed (clear by less than kSuspendedGap dx, part of it) at x = 0.4.
    auto crater = [](double x) {
        return x > 0.1 && x < 0.11 ? 0.1 : std::max(0.0, 0.03 * (1.0 - std::abs(x - 0.25) / 0.06));
    };
    auto scoured = bed(0.0, 0.5, crater, none);
    const SurfaceProfile cut = soilSurface(scoured, 2, {0, 0}, 0.0, 0.5, kDx, kDx, 0.0);
    for (std::size_t k = 0; k < cut.height.size(); ++k)
        if (k != 40) scoured.push_back({cut.centre(k), cut.height[k] + 2.0 * kDx, 0});
    scoured.push_back({0.405, 0.1 + 0.5 * kDx + 0.5 * kDx, 0});
    const SurfaceProfile p = soilSurface(scoured, 2, {0, 0}, 0.0, 0.5, kDx, kDx, 0.0);
    for (std::size_t k = 0; k < p.height.size(); ++k)
        if (k == 40)
            EXPECT_NEAR(p.height[k], 0.1 + 1.5 * kDx, 1e-12) << "the grain on the bed is its top";
        else
            EXPECT_NEAR(p.height[k], cut.height[k], 1e-12) << "column " << k;
    EXPECT_NEAR(p.height[10], 0.0, 1e-12) << "scoured to the bottom under suspended grains";
}

TEST(ScourProfile, ACrackInsideTheBedDoesNotCutItsSurface) {
    // A bed lifted 3 dx off its bottom row (the bed torn off the floor): the surface stays its
    // top, 0.1 m + 3 dx.
    auto lifted = bed(0.0, 0.5, none, none);
    for (auto& q : lifted)
        if (q[1] > kDx) q[1] += 3 * kDx;
    const SurfaceProfile p = soilSurface(lifted, 2, {0, 0}, 0.0, 0.5, 2 * kDx, kDx, 0.0);
    for (double h : p.height) EXPECT_NEAR(h, 0.1 + 3 * kDx, 1e-12);
}

TEST(ScourProfile, RadialProfileOfAConicalCraterIn3D) {
    // A cone 0.02 m deep and 0.05 m in radius about the vertical axis through (0.2, 0.2).
    std::vector<std::array<double, 3>> flat, scoured;
    for (double x = 0.005; x < 0.4; x += kDx)
        for (double y = 0.005; y < 0.4; y += kDx) {
            const double r = std::hypot(x - 0.2, y - 0.2);
            const double top = 0.1 - std::max(0.0, 0.02 * (1.0 - r / 0.05));
            for (double z = 0.005; z < 0.1; z += kDx) {
                flat.push_back({x, y, z});
                if (z + 0.5 * kDx <= top + 1e-9) scoured.push_back({x, y, z});
            }
        }
    const SurfaceProfile p0 = soilSurface(flat, 3, {0.2, 0.2}, 0.0, 0.2, kDx, kDx, 0.0);
    const SurfaceProfile p1 = soilSurface(scoured, 3, {0.2, 0.2}, 0.0, 0.2, kDx, kDx, 0.0);
    const ScourMeasures m = measureScour(p0, p1, 0.0);
    EXPECT_NEAR(m.axisDepth, 0.02, 0.01 + 1e-9);
    EXPECT_NEAR(m.width, 0.10, 3 * kDx);
}
