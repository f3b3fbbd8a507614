// The cylinder shape (io/shapes/CylinderShape.h): a round nozzle's buffer and pipe, a round
// tank. Reference: the cylinder's volume pi (R^2 - r_i^2) L over dx^3, and the scene's lattice
// (k + 1/2) dx. Tolerance: the lattice's staircase, 4 % of the count for R = 10 dx.

#include "core/Dictionary.h"
#include "core/Error.h"
#include "core/Registry.h"
#include "io/shapes/Shape.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>

using namespace tfsph;

namespace {

constexpr double kDx = 0.01;

template <int D> std::vector<Vec<D>> cylinder(const std::string& keys) {
    const auto d = Dictionary::fromString("{shape: cylinder, " + keys + "}", "constant/geometry");
    return Registry<Shape<D>>::instance().create(d, "shape")->generate({kDx, 3});
}

bool onLattice(double v) {
    const double k = v / kDx - 0.5;
    return std::abs(k - std::round(k)) < 1e-9;
}

} // namespace

TEST(CylinderShape, FillsTheVolumeOnTheScenesLattice) {
    const auto pts = cylinder<3>("base: [0.1, 0.2, 0], axis: [0, 0, 0.3], radius: 0.1");
    const double expected = M_PI * 0.1 * 0.1 * 0.3 / std::pow(kDx, 3);
    EXPECT_NEAR(static_cast<double>(pts.size()), expected, 0.04 * expected);
    for (const auto& x : pts) {
        EXPECT_LT(std::hypot(x[0] - 0.1, x[1] - 0.2), 0.1);
        EXPECT_GT(x[2], 0.0);
        EXPECT_LT(x[2], 0.3);
        for (int d = 0; d < 3; ++d) EXPECT_TRUE(onLattice(x[d])) << x.transpose();
    }
}

TEST(CylinderShape, ATubeLeavesItsBoreEmpty) {
    const auto pts =
        cylinder<3>("base: [0, 0, 0.2], axis: [0, 0, -0.1], radius: 0.1, innerRadius: 0.05");
    const double expected = M_PI * (0.01 - 0.0025) * 0.1 / std::pow(kDx, 3);
    EXPECT_NEAR(static_cast<double>(pts.size()), expected, 0.04 * expected);
    for (const auto& x : pts) {
        EXPECT_GE(std::hypot(x[0], x[1]), 0.05);
        EXPECT_GT(x[2], 0.1);
        EXPECT_LT(x[2], 0.2);
    }
}

TEST(CylinderShape, AClipBoxKeepsTheHalfOnOneSideOfAMirror) {
    const auto whole = cylinder<3>("base: [0, 0, 0], axis: [0, 0, 0.1], radius: 0.1");
    const auto half = cylinder<3>("base: [0, 0, 0], axis: [0, 0, 0.1], radius: 0.1, clip: {min: "
                                  "[-1, 0, -1], max: [1, 1, 1]}");
    EXPECT_EQ(2 * half.size(), whole.size()) << "the lattice is symmetric about y = 0";
    for (const auto& x : half) EXPECT_GT(x[1], 0.0);
}

TEST(CylinderShape, AnInclinedAxisKeepsTheRadius) {
    const auto pts = cylinder<3>("base: [0, 0, 0], axis: [0.2, 0.2, 0], radius: 0.1");
    const Vec<3> a = Vec<3>(1, 1, 0).normalized();
    const double expected = M_PI * 0.1 * 0.1 * std::sqrt(0.08) / std::pow(kDx, 3);
    EXPECT_NEAR(static_cast<double>(pts.size()), expected, 0.04 * expected);
    for (const auto& x : pts) EXPECT_LT((x - x.dot(a) * a).norm(), 0.1);
}

TEST(CylinderShape, BadKeysAndTwoDimensionsAreRefused) {
    auto refused = [](auto make, const std::string& text) {
        try {
            make();
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    };
    refused([] { cylinder<2>("base: [0, 0], axis: [0, 1], radius: 0.1"); }, "a 3D shape");
    refused([] { cylinder<3>("base: [0, 0, 0], axis: [0, 0, 0], radius: 0.1"); },
            "must not be zero");
    refused([] { cylinder<3>("base: [0, 0, 0], axis: [0, 0, 1], radius: 0.1, innerRadius: 0.1"); },
            "less than radius");
    refused([] { cylinder<3>("base: [0, 0, 0], axis: [0, 0, 1], radius: -1"); }, "radius");
    refused(
        [] {
            cylinder<3>(
                "base: [0, 0, 0], axis: [0, 0, 1], radius: 1, clip: {min: [0, 0, 0], max: [1, "
                "0, 1]}");
        },
        "must exceed min");
}
