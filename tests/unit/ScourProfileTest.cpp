// The soil surface and the scour measures of tfsphScourProfile (io/ScourProfile.h) on beds of
// lattice particles with a crater and a dune cut to known sizes. Reference: the sizes cut.
// Tolerance: a column width (the profile's resolution) for positions and widths, exact for
// depths on the lattice.
//
// The erosion budget (ScourProfileErosion) on the same beds, each particle followed by its id:
// compacted in place, dug into a dune, lifted into suspension, lost. Reference: the volumes moved
// (exact sums of the particles' m / rho). Tolerance: exact (1e-12) for the particle sums; for the
// surface's drop the top half particle's compaction, (1 - s) dx/2 per column (the surface takes
// the top particle's half height as dx/2 whatever its packing); the budget within
// kBudgetTolerance. Each test also fails the old measure, the surface drop taken as the crater.

#include "io/ScourProfile.h"

#include "core/Error.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <functional>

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

namespace {

/// Particles with ids 0, 1, ... and the volume dx^2 (2D) or dx^3 (3D) each, read from `source`.
SoilParticles particles(const std::vector<std::array<double, 3>>& points, int dimension,
                        const std::string& source = "initial.vtp") {
    SoilParticles p{source, points, {}, {}};
    for (std::size_t i = 0; i < points.size(); ++i) {
        p.id.push_back(static_cast<std::int64_t>(i));
        p.volume.push_back(std::pow(kDx, dimension));
    }
    return p;
}

/// The 2D profile over [0, 0.5) in columns dx wide on the floor y = 0.
ProfileLayout layout2D() {
    return {2, {0, 0}, 0.0, 0.5, kDx, kDx, 0.0};
}

/// Moves every particle of `p` with `where(x)` down towards the floor by the factor s, its density
/// raised by 1/s (mass kept: volume times s). Returns the volume the moved particles lost.
double compact(SoilParticles& p, double s, const std::function<bool(double)>& where) {
    double lost = 0.0;
    for (std::size_t i = 0; i < p.points.size(); ++i) {
        if (!where(p.points[i][0])) continue;
        p.points[i][1] *= s;
        lost += (1 - s) * p.volume[i];
        p.volume[i] *= s;
    }
    return lost;
}

/// The crater of CraterAndDuneOfKnownSize: 0.03 m deep at x = 0.25, 0.12 m wide at the top.
double cutDepth(double x) {
    return std::max(0.0, 0.03 * (1.0 - std::abs(x - 0.25) / 0.06));
}
bool underCrater(double x) {
    return std::abs(x - 0.25) < 0.06;
}

/// The flat bed of `bed` split: the particles (ids kept) inside the crater's cut and the rest.
std::pair<SoilParticles, SoilParticles> dig(const SoilParticles& flat) {
    SoilParticles cut{"now.vtp", {}, {}, {}}, rest{"now.vtp", {}, {}, {}};
    for (std::size_t i = 0; i < flat.points.size(); ++i) {
        const auto& q = flat.points[i];
        SoilParticles& to = q[1] + 0.5 * kDx > 0.1 - cutDepth(q[0]) + 1e-9 ? cut : rest;
        to.points.push_back(q);
        to.id.push_back(flat.id[i]);
        to.volume.push_back(flat.volume[i]);
    }
    return {cut, rest};
}

/// `extra` appended to `p`, placed at `where(j)` (the j-th of them).
void place(SoilParticles& p, const SoilParticles& extra,
           const std::function<std::array<double, 3>(std::size_t)>& where) {
    for (std::size_t j = 0; j < extra.points.size(); ++j) {
        p.points.push_back(where(j));
        p.id.push_back(extra.id[j]);
        p.volume.push_back(extra.volume[j]);
    }
}

} // namespace

TEST(ScourProfileErosion, TheFirstOutputAgainstItselfIsAllZero) {
    const auto initial = particles(bed(0.0, 0.5, none, none), 2);
    const ErosionBudget budget(initial, layout2D());
    EXPECT_NEAR(budget.bedVolume(), 0.05, 1e-12);
    const ErosionMeasures m = budget.measure(initial);
    for (double v : {m.dropArea, m.riseArea, m.eroded, m.deposited, m.settlement, m.suspended,
                     m.lost, m.residual})
        EXPECT_EQ(v, 0.0);
}

TEST(ScourProfileErosion, UniformCompactionIsSettlementNotErosion) {
    // (a) The whole bed compacted to s = 0.9 of its height, no particle leaving: the surface
    // drops 9.5 mm, none of it erosion.
    const double s = 0.9;
    const auto initial = particles(bed(0.0, 0.5, none, none), 2);
    auto now = initial;
    const double volumeLost = compact(now, s, [](double) { return true; });
    const ErosionBudget budget(initial, layout2D());
    const ErosionMeasures m = budget.measure(now);
    EXPECT_EQ(m.eroded, 0.0) << "the old measure would call the drop " << m.dropArea << " eroded";
    EXPECT_EQ(m.deposited, 0.0);
    EXPECT_EQ(m.suspended, 0.0);
    EXPECT_NEAR(m.settlement, volumeLost, 1e-12);
    EXPECT_NEAR(m.settlement, (1 - s) * 0.05, 1e-12);
    EXPECT_NEAR(m.dropArea, m.settlement, (1 - s) * 0.5 * kDx * 0.5 + 1e-12);
    EXPECT_LT(std::abs(m.residualFraction), kBudgetTolerance);
    const ScourMeasures asToday = measureScour(budget.initialSurface(), m.surface, 0.25);
    const ScourMeasures erosion = measureScour(budget.initialSurface(), m.erosionSurface, 0.25);
    EXPECT_NEAR(asToday.axisDepth, (1 - s) * (0.1 - 0.5 * kDx), 1e-12);
    EXPECT_EQ(erosion.axisDepth, 0.0) << "no crater by erosion";
    for (std::size_t k = 0; k < m.settlementDepth.size(); ++k)
        EXPECT_NEAR(m.settlementDepth[k], (1 - s) * 0.1, 1e-12) << "column " << k;
}

TEST(ScourProfileErosion, ACraterDugIntoADuneOverACompactedBed) {
    // (b) The crater's particles piled into a dune 10 columns wide on the bed at x = 0.35, the
    // soil left under the crater compacted to s = 0.95 (as under a jet): the eroded area is the
    // crater's, the deposited the dune's; the surface's drop is both crater and settlement.
    const double s = 0.95;
    const auto initial = particles(bed(0.0, 0.5, none, none), 2);
    auto [cut, now] = dig(initial);
    const double craterArea = static_cast<double>(cut.points.size()) * kDx * kDx;
    const double volumeLost = compact(now, s, underCrater);
    place(now, cut, [](std::size_t j) {
        return std::array<double, 3>{0.355 + static_cast<double>(j % 10) * kDx,
                                     0.105 + static_cast<double>(j / 10) * kDx, 0.0};
    });
    const ErosionBudget budget(initial, layout2D());
    const ErosionMeasures m = budget.measure(now);
    EXPECT_NEAR(m.eroded, craterArea, 1e-12);
    EXPECT_NEAR(m.deposited, craterArea, 1e-12);
    EXPECT_NEAR(m.riseArea, craterArea, 1e-12) << "the dune on the surface";
    EXPECT_NEAR(m.settlement, volumeLost, 1e-12);
    EXPECT_GT(m.settlement, 0.1 * craterArea);
    EXPECT_NEAR(m.dropArea, craterArea + m.settlement, (1 - s) * 0.5 * kDx * 0.12 + 1e-12)
        << "the old measure: all of it the crater";
    EXPECT_EQ(m.suspended, 0.0);
    EXPECT_LT(std::abs(m.residualFraction), kBudgetTolerance);
    const ScourMeasures asToday = measureScour(budget.initialSurface(), m.surface, 0.25);
    const ScourMeasures erosion = measureScour(budget.initialSurface(), m.erosionSurface, 0.25);
    EXPECT_NEAR(erosion.axisDepth, 0.03, 1e-12) << "the crater cut";
    EXPECT_GT(asToday.axisDepth, 0.03 + 0.5 * (1 - s) * 0.07) << "crater and settlement";
}

TEST(ScourProfileErosion, GrainsLiftedIntoSuspensionAreErodedNotBed) {
    // (c) The crater's particles held 2.5 dx apart (suspended, kSuspendedGap) over the crater,
    // the bed under it compacted to s = 0.95: eroded and suspended, not deposited, not the bed.
    const double s = 0.95;
    const auto initial = particles(bed(0.0, 0.5, none, none), 2);
    auto [cut, now] = dig(initial);
    const double craterArea = static_cast<double>(cut.points.size()) * kDx * kDx;
    compact(now, s, underCrater);
    const SurfaceProfile bedOnly = ErosionBudget(initial, layout2D()).measure(now).surface;
    place(now, cut, [](std::size_t j) {
        return std::array<double, 3>{0.195 + static_cast<double>(j % 12) * kDx,
                                     0.1 + 2.5 * kDx * static_cast<double>(j / 12 + 1), 0.0};
    });
    const ErosionBudget budget(initial, layout2D());
    const ErosionMeasures m = budget.measure(now);
    EXPECT_NEAR(m.eroded, craterArea, 1e-12);
    EXPECT_NEAR(m.suspended, craterArea, 1e-12);
    EXPECT_EQ(m.deposited, 0.0) << "suspended grains are not a dune";
    EXPECT_EQ(m.riseArea, 0.0);
    EXPECT_GT(m.dropArea, craterArea + 0.25 * m.settlement) << "the old measure's crater";
    for (std::size_t k = 0; k < m.surface.height.size(); ++k)
        EXPECT_EQ(m.surface.height[k], bedOnly.height[k]) << "column " << k;
    EXPECT_NEAR(measureScour(budget.initialSurface(), m.erosionSurface, 0.25).axisDepth, 0.03,
                1e-12);
    EXPECT_LT(std::abs(m.residualFraction), kBudgetTolerance);
}

TEST(ScourProfileErosion, SoilLostFromTheOutputLeavesTheBudgetOpen) {
    // (d) The crater's particles gone from the output (mass lost, 3.6 % of the bed): the
    // surface shows a crater that no particle explains; the residual says so.
    const auto initial = particles(bed(0.0, 0.5, none, none), 2);
    const auto [cut, now] = dig(initial);
    const double craterArea = static_cast<double>(cut.points.size()) * kDx * kDx;
    const ErosionBudget budget(initial, layout2D());
    const ErosionMeasures m = budget.measure(now);
    EXPECT_EQ(m.eroded, 0.0);
    EXPECT_NEAR(m.lost, craterArea, 1e-12);
    EXPECT_NEAR(m.dropArea, craterArea, 1e-12);
    EXPECT_NEAR(m.residual, craterArea, 1e-12);
    EXPECT_GT(m.residualFraction, kBudgetTolerance) << "reported as not closed";
}

TEST(ScourProfileErosion, ABedsEdgeInsideAWideColumnIsBudgetedPerSpacing) {
    // A bed x in [0, 0.25) under profile columns 2 dx wide: the edge column [0.24, 0.26) is half
    // bed. Its face slumps: the top 3 particles of x = 0.245 land on the floor at x = 0.255, soil
    // that left the bed although it stays in the wide column under its initial surface.
    const auto initial = particles(bed(0.0, 0.25, none, none), 2);
    auto now = initial;
    int moved = 0;
    for (auto& q : now.points)
        if (std::abs(q[0] - 0.245) < 1e-9 && q[1] > 0.07) {
            q = {0.255, q[1] - 0.07, 0.0};
            ++moved;
        }
    ASSERT_EQ(moved, 3);
    const ErosionBudget budget(initial, {2, {0, 0}, 0.0, 0.5, 2 * kDx, kDx, 0.0});
    const ErosionMeasures m = budget.measure(now);
    EXPECT_NEAR(m.eroded, 3 * kDx * kDx, 1e-12) << "a budget in the wide columns finds none";
    EXPECT_NEAR(m.deposited, 3 * kDx * kDx, 1e-12);
    EXPECT_NEAR(m.dropArea, 3 * kDx * kDx, 1e-12);
    EXPECT_NEAR(m.riseArea, 3 * kDx * kDx, 1e-12);
    EXPECT_NEAR(m.residual, 0.0, 1e-12);
}

TEST(ScourProfileErosion, CompactionOfAHalfBedIn3DIsSettlement) {
    // A bed on one side of a mirror through the jet's axis (half of every ring about it),
    // compacted to s = 0.9: volumes in m^3, the rings' footprints half their area.
    const double s = 0.9;
    std::vector<std::array<double, 3>> points;
    for (double x = 0.005; x < 0.4; x += kDx)
        for (double y = 0.205; y < 0.4; y += kDx)
            for (double z = 0.005; z < 0.05; z += kDx) points.push_back({x, y, z});
    const auto initial = particles(points, 3);
    auto now = initial;
    for (std::size_t i = 0; i < now.points.size(); ++i) {
        now.points[i][2] *= s;
        now.volume[i] *= s;
    }
    const ErosionBudget budget(initial, {3, {0.2, 0.2}, 0.0, 0.2, kDx, kDx, 0.0});
    EXPECT_NEAR(budget.bedVolume(), 0.05 * 0.5 * M_PI * 0.04, 0.05 * budget.bedVolume())
        << "the half disc of radius 0.2 m";
    const ErosionMeasures m = budget.measure(now);
    EXPECT_EQ(m.eroded, 0.0);
    EXPECT_NEAR(m.settlement, (1 - s) * budget.bedVolume(), 1e-12);
    EXPECT_NEAR(m.dropArea, m.settlement, m.settlement * 0.5 * kDx / 0.05 + 1e-12);
    EXPECT_LT(std::abs(m.residualFraction), kBudgetTolerance);
    EXPECT_EQ(measureScour(budget.initialSurface(), m.erosionSurface, 0.0).axisDepth, 0.0);
}

TEST(ScourProfileErosion, MissingArraysAndForeignIdsAreErrorsNamingFileAndArray) {
    VtpData data;
    data.points = {{0.005, 0.005, 0}, {0.015, 0.005, 0}};
    data.arrays["mass"] = {1, {0.185, 0.185}};
    data.arrays["density"] = {1, {1850, 1850}};
    std::string e = test::errorOf([&] { soilParticles(data, "VTK/soil/soil_000000.vtp"); });
    EXPECT_NE(e.find("VTK/soil/soil_000000.vtp"), std::string::npos) << e;
    EXPECT_NE(e.find("'id'"), std::string::npos) << e;
    data.arrays["id"] = {1, {0, 1}};
    data.arrays.erase("mass");
    e = test::errorOf([&] { soilParticles(data, "soil_000004.vtp"); });
    EXPECT_NE(e.find("'mass'"), std::string::npos) << e;
    data.arrays["mass"] = {1, {0.185}};
    e = test::errorOf([&] { soilParticles(data, "soil_000004.vtp"); });
    EXPECT_NE(e.find("'mass' has 1 values"), std::string::npos) << e;
    data.arrays["mass"] = {1, {0.185, 0.185}};
    const SoilParticles initial = soilParticles(data, "soil_000000.vtp");
    EXPECT_NEAR(initial.volume[1], 1e-4, 1e-16);

    const ErosionBudget budget(initial, {2, {0, 0}, 0.0, 0.02, kDx, kDx, 0.0});
    SoilParticles foreign = initial;
    foreign.source = "soil_000007.vtp";
    foreign.id[1] = 42;
    e = test::errorOf([&] { budget.measure(foreign); });
    EXPECT_NE(e.find("soil_000007.vtp: soil particle id 42 is not in the first output "
                     "soil_000000.vtp"),
              std::string::npos)
        << e;
    foreign.id[1] = 0;
    e = test::errorOf([&] { budget.measure(foreign); });
    EXPECT_NE(e.find("soil_000007.vtp: soil particle id 0 appears twice"), std::string::npos) << e;
}
