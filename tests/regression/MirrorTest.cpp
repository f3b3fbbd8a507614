// The mirror condition (a symmetry plane with image particles made at run time): a column that is
// symmetric about x = 0 (test::symmetricColumn) run whole, and its right half run against a
// mirror at x = 0. The images carry their parents' fields (vectors reflected, the soil's stress
// mirrored), so the half scene sums what the whole one sums, in another order.
// Reference: the whole scene's right half. Metric: the largest distance between a particle of
// the half run and the same particle (same start) of the whole run. Tolerance: round-off early
// on (1e-12 m after 200 steps); later, where a plastic flow amplifies round-off, three times the
// whole run's own departure from symmetry (ten times in the mixture, where it is 1e-9 m). A
// missing, stale or wrongly mirrored image moves the
// particles by a fair part of dx within tens of steps: the half column without a mirror is the
// control that the metric sees it.

#include "boundaries/ImageCopy.h"
#include "boundaries/Inlet.h"
#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

using namespace tfsph;

namespace {

using Lattice = std::pair<long, long>; ///< a start position in half spacings

/// Positions by start position after `steps` steps of at most 2.5e-4 s.
std::map<Lattice, Vec<2>> run(const std::string& dir, int steps, std::size_t phase) {
    Case c(dir);
    Scene<2> s(c);
    std::map<Index, Lattice> start;
    const ParticleSet<2>& set = s.phase(phase);
    for (std::size_t i = 0; i < set.size(); ++i) {
        const Vec<2>& x = set.position()[i];
        start[set.id()[i]] = {std::lround(x[0] / 0.005), std::lround(x[1] / 0.005)};
    }
    for (int k = 0; k < steps; ++k) s.advance(2.5e-4);
    std::map<Lattice, Vec<2>> out;
    for (std::size_t i = 0; i < set.size(); ++i) out[start.at(set.id()[i])] = set.position()[i];
    return out;
}

struct Agreement {
    double largest = 0.0;   ///< the largest distance between a particle in both runs [m]
    double asymmetry = 0.0; ///< the whole run's own: a particle against its mirror partner [m]
    double front = 0.0;     ///< the whole run's largest x [m]
    std::size_t matched = 0;
};

/// A key of a case dictionary that a comparison sets in both scenes.
struct CaseKey {
    std::string file, key, value;
};

/// Phase `k` of the whole and the half scene of test::symmetricColumn(`phase`), with `keys` set.
Agreement compare(const std::string& phase, int steps, const std::string& mirror, std::size_t k = 0,
                  const std::vector<CaseKey>& keys = {}) {
    const std::string wholeDir = test::symmetricColumn("mirrorWhole" + phase, phase, false);
    const std::string halfDir = test::symmetricColumn("mirrorHalf" + phase, phase, true, mirror);
    for (const auto& dir : {wholeDir, halfDir})
        for (const CaseKey& c : keys) test::setKey(dir, c.file, c.key, c.value);
    const auto whole = run(wholeDir, steps, k);
    const auto half = run(halfDir, steps, k);
    Agreement a;
    for (const auto& [key, x] : half) {
        a.largest = std::max(a.largest, (x - whole.at(key)).norm());
        ++a.matched;
    }
    for (const auto& [key, y] : whole) {
        const Vec<2>& partner = whole.at({-key.first, key.second});
        a.asymmetry = std::max(a.asymmetry, std::hypot(y[0] + partner[0], y[1] - partner[1]));
        a.front = std::max(a.front, y[0]);
    }
    std::cout << phase << " phase " << k << ", " << steps << " steps: half against whole "
              << a.largest << " m, whole against its mirror image " << a.asymmetry << " m, front "
              << a.front << " m\n";
    return a;
}

const std::string kMirror = "{type: mirror, point: [0, 0], normal: [1, 0]}";

} // namespace

TEST(Mirror, HalfDamBreakFollowsTheWholeOne) {
    // 0.15 s of the collapse: the surge has run 0.09 m from the column.
    const Agreement a = compare("water", 600, kMirror);
    EXPECT_EQ(a.matched, 200u);
    EXPECT_GT(a.front, 0.18);
    EXPECT_LT(a.largest, 1e-6);
    EXPECT_LT(a.largest, 3.0 * a.asymmetry + 1e-12);
}

TEST(Mirror, HalfSoilCollapseFollowsTheWholeOneToRoundOff) {
    const Agreement a = compare("soil", 200, kMirror);
    EXPECT_EQ(a.matched, 200u);
    EXPECT_LT(a.largest, 1e-12);
}

TEST(Mirror, HalfSoilCollapseStaysWithinTheWholeOnesOwnAsymmetry) {
    // 0.09 s: the toe has run 0.04 m; the plastic flow has grown round-off to 1e-5 m.
    const Agreement a = compare("soil", 1200, kMirror);
    EXPECT_GT(a.front, 0.14);
    EXPECT_LT(a.largest, 3.0 * a.asymmetry + 1e-12);
    EXPECT_LT(a.largest, 1e-3);
}

TEST(Mirror, WithoutTheMirrorTheHalfColumnDeparts) {
    const Agreement a = compare("water", 100, "");
    EXPECT_GT(a.largest, 1e-3) << "the metric must see a missing mirror";
}

TEST(Mirror, ImagesReflectVectorsAndMirrorTensors) {
    ParticleSet<3> set("soil");
    set.declare({"stress", FieldKind::symmetricTensor, "Pa", true});
    set.append({Vec<3>(0.3, 0.2, 0.1)}, 7);
    set.vector("velocity")[0] = Vec<3>(1, 2, 3);
    const char* names[] = {"stress_xx", "stress_yy", "stress_zz",
                           "stress_xy", "stress_xz", "stress_yz"};
    for (int q = 0; q < 6; ++q) set.scalar(names[q])[0] = q + 1.0;
    set.scalar("stress_xyRate")[0] = 5.0;
    set.scalar("mass")[0] = 2.0;
    ImageMap<3> m; // the plane x = 0.1
    m.R(0, 0) = -1.0;
    m.b = Vec<3>(0.2, 0, 0);
    ParticleSet<3> image = imageStructure(set, "image");
    image.resize(1);
    ImageCopy<3>(set, image, m).copy(0, 0);
    EXPECT_EQ(image.id()[0], 7);
    EXPECT_NEAR((image.position()[0] - Vec<3>(-0.1, 0.2, 0.1)).norm(), 0.0, 1e-15);
    EXPECT_EQ(image.vector("velocity")[0], Vec<3>(-1, 2, 3));
    EXPECT_EQ(image.scalar("mass")[0], 2.0);
    // R sigma R^T with R = diag(-1, 1, 1): the shear components with one x index change sign.
    const double expected[] = {1, 2, 3, -4, -5, 6};
    for (int q = 0; q < 6; ++q) EXPECT_EQ(image.scalar(names[q])[0], expected[q]) << names[q];
    EXPECT_EQ(image.scalar("stress_xyRate")[0], -5.0);
}

TEST(Mirror, ACrossedParticleIsReflectedBack) {
    const std::string dir = test::symmetricColumn("mirrorCrossed", "water", true);
    Case c(dir);
    Scene<2> s(c);
    s.phase().position()[0][0] = -0.002;
    s.phase().vector("velocity")[0] = Vec<2>(-0.5, 0.1);
    s.advance(1e-6);
    EXPECT_GT(s.phase().position()[0][0], 0.0);
    EXPECT_GT(s.phase().vector("velocity")[0][0], 0.0);
}

TEST(Mirror, TheSceneReportStatesItsPlane) {
    Case c(test::symmetricColumn("mirrorReport", "water", true));
    Scene<2> s(c);
    bool found = false;
    for (const auto& line : s.describe())
        found = found || line.find("symmetry: images of the particles across the plane through "
                                   "(0, 0) with normal (1, 0)") != std::string::npos;
    EXPECT_TRUE(found);
}

TEST(Mirror, HalfSubmergedCollapseFollowsTheWholeOne) {
    // The two-fluid mixture: the soil sees the water's images (buoyancy, drag, Eq. 20), the
    // water the soil's (Eqs. 23-24, drag), the walls both (their phi_s).
    // 100 steps: round-off, within the whole run's own asymmetry (2.5e-12 m) plus 1e-12 m.
    const Agreement early = compare("mixture", 100, kMirror, 1);
    EXPECT_EQ(early.matched, 80u);
    EXPECT_LT(early.largest, early.asymmetry + 1e-12);
    // 0.2 s: round-off grown to 1e-9 m in both runs (a missing image term moves the particles
    // by 1e-4 m and more).
    const Agreement late = compare("mixture", 800, kMirror, 1);
    EXPECT_LT(late.largest, 10.0 * late.asymmetry + 1e-12);
    EXPECT_LT(late.largest, 1e-6);
}

TEST(Mirror, HalfSubmergedWaterFollowsTheWholeOne) {
    const Agreement a = compare("mixture", 800, kMirror, 0);
    EXPECT_GT(a.front, 0.39);
    EXPECT_LT(a.largest, 10.0 * a.asymmetry + 1e-12);
    EXPECT_LT(a.largest, 1e-6);
}

TEST(Mirror, HalfSubmergedCollapseFollowsTheWholeOneInTheExchangeForm) {
    // The exchange form reads the water's pressure gradient and N_a at the water's images.
    const Agreement a =
        compare("mixture", 100, kMirror, 1,
                {{"constant/phaseProperties", "interactions.mixture.porePressure", "exchange"}});
    EXPECT_LT(a.largest, a.asymmetry + 1e-12);
}

TEST(Mirror, HalfSubmergedCollapseFollowsTheWholeOneOnThePairwiseSlip) {
    // The default reads each image's interpolated slip, R times its parent's (the tests above);
    // the paper's pairwise slip reads the images' velocities alone.
    const Agreement a =
        compare("mixture", 100, kMirror, 1,
                {{"system/sphSchemes", "interactions.mixture.dragSlip", "pairwise"}});
    EXPECT_EQ(a.matched, 80u);
    EXPECT_LT(a.largest, a.asymmetry + 1e-12);
}

/// Building the scene of `dir` fails with an InputError whose message holds `text`.
static void expectRefused(const std::string& dir, const std::string& text) {
    Case c(dir);
    try {
        Scene<2> s(c);
        FAIL() << "the scene must be refused with '" << text << "'";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

TEST(Mirror, ImagingOnePhaseOfAnInteractionIsRefused) {
    expectRefused(
        test::symmetricColumn("mirrorOnePhase", "mixture", true,
                              "{type: mirror, point: [0, 0], normal: [1, 0], phases: [soil]}"),
        "acts on both phases of an interaction or on neither");
}

TEST(Mirror, TwoMirrorsThatMeetAtACornerAreRefused) {
    const std::string dir = test::symmetricColumn("mirrorCorner", "water", true);
    test::setKey(dir, "constant/boundaryConditions", "floorMirror",
                 "{type: mirror, point: [0, -0.05], normal: [0, 1]}");
    expectRefused(dir, "needs images of images");
}

TEST(Mirror, ANozzleOnThePlaneFeedsItsHalfOfTheJet) {
    // test::symmetricJet: 0.1 s, the jet has reached the pool. Reference: the whole jet. Metric:
    // the count inserted (exactly half), and the largest distance of a particle of the half run
    // (those of the pool by start, those inserted to the nearest) from the whole run's.
    // Tolerance: that of the half dam break (round-off, amplified by the flow).
    std::vector<Vec<2>> inserted[2];
    std::map<Index, Vec<2>> start[2], end[2];
    std::int64_t count[2] = {0, 0};
    for (int half = 0; half < 2; ++half) {
        Case c(test::symmetricJet(half ? "mirrorJetHalf" : "mirrorJetWhole", half));
        Scene<2> s(c);
        const ParticleSet<2>& water = s.phase();
        for (std::size_t i = 0; i < water.size(); ++i)
            start[half][water.id()[i]] = water.position()[i];
        while (s.time() < 0.1) s.advance(2.5e-4);
        count[half] = dynamic_cast<const Inlet&>(s.condition(1)).insertedCount();
        for (std::size_t i = 0; i < water.size(); ++i)
            (start[half].count(water.id()[i]) ? end[half][water.id()[i]] = water.position()[i]
                                              : inserted[half].emplace_back(water.position()[i]));
    }
    EXPECT_EQ(2 * count[1], count[0]);
    EXPECT_GE(count[1], 4 * 19) << "0.1 s at 1 m/s: 20 rows of 4";
    ASSERT_EQ(inserted[1].size(), static_cast<std::size_t>(count[1]));
    auto key = [](const Vec<2>& x) {
        return Lattice{std::lround(x[0] / 0.0025), std::lround(x[1] / 0.0025)};
    };
    std::map<Lattice, Vec<2>> whole;
    for (const auto& [id, x] : end[0]) whole[key(start[0].at(id))] = x;
    double largest = 0.0, asymmetry = 0.0;
    for (const auto& [id, x] : end[1])
        largest = std::max(largest, (x - whole.at(key(start[1].at(id)))).norm());
    for (const auto& [k, y] : whole) {
        const Vec<2>& partner = whole.at({-k.first, k.second});
        asymmetry = std::max(asymmetry, std::hypot(y[0] + partner[0], y[1] - partner[1]));
    }
    for (const auto& x : inserted[1]) {
        double nearest = 1.0;
        for (const auto& y : inserted[0]) nearest = std::min(nearest, (x - y).norm());
        largest = std::max(largest, nearest);
    }
    std::cout << "half jet against whole: " << largest << " m, whole against its mirror image "
              << asymmetry << " m, inserted " << count[1] << " of " << count[0] << "\n";
    EXPECT_LT(largest, 1e-6);
    EXPECT_LT(largest, 3.0 * asymmetry + 1e-12);
}
