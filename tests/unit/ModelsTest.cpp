// Material-point tests of the EOS models, the wall friction models' coefficients and the Martin &
// Moyce front metric.

#include "core/Dictionary.h"
#include "core/Registry.h"
#include "io/MartinMoyce.h"
#include "models/eos/EquationOfState.h"
#include "models/wallFriction/WallFriction.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>

using namespace tfsph;

namespace {

std::unique_ptr<EquationOfState> eos(const std::string& yaml) {
    auto d = Dictionary::fromString(yaml, "test");
    auto e = Registry<EquationOfState>::instance().create(d);
    e->setReference(1000.0, 20.0);
    return e;
}

TEST(EquationOfState, TaitEq9AndInverse) {
    auto e = eos("type: Tait\ngamma: 7");
    const double B = 1000.0 * 400.0 / 7.0;
    EXPECT_DOUBLE_EQ(e->pressure(1000.0), 0.0);
    EXPECT_NEAR(e->pressure(1020.0), B * (std::pow(1.02, 7) - 1.0), 1e-8);
    for (double p : {-1e4, 0.0, 1e3, 5e4})
        EXPECT_NEAR(e->pressure(e->density(p)), p, 1e-8 * (1 + std::abs(p)));
    EXPECT_NEAR(e->soundSpeed(1000.0), 20.0, 1e-12);
    // c^2 = dp/drho
    const double r = 1010.0, d = 1e-4;
    EXPECT_NEAR(std::pow(e->soundSpeed(r), 2), (e->pressure(r + d) - e->pressure(r - d)) / (2 * d),
                1e-4);
}

TEST(EquationOfState, LinearAndArrayEvaluation) {
    auto e = eos("type: linear");
    double rho[3] = {990, 1000, 1010}, p[3], c[3];
    e->evaluate(rho, p, c, 3);
    EXPECT_DOUBLE_EQ(p[0], -4000.0);
    EXPECT_DOUBLE_EQ(p[2], 4000.0);
    EXPECT_DOUBLE_EQ(c[1], 20.0);
    EXPECT_DOUBLE_EQ(e->density(4000.0), 1010.0);
}

TEST(EquationOfState, TaitRejectsOutOfRangeGamma) {
    EXPECT_THROW(eos("type: Tait\ngamma: 0.5"), InputError);
}

WallFrictionCoefficients wallFriction(const std::string& yaml) {
    return Registry<WallFriction>::instance()
        .create(Dictionary::fromString(yaml, "boundaryConditions"))
        ->coefficients();
}

TEST(WallFriction, CoulombReadsItsAngleAndDashpot) {
    const WallFrictionCoefficients plain = wallFriction("type: Coulomb");
    EXPECT_TRUE(plain.coulomb);
    EXPECT_TRUE(std::isnan(plain.frictionAngle)) << "default: the soil's own angle";
    EXPECT_EQ(plain.normalDamping, 0.0);
    const WallFrictionCoefficients set =
        wallFriction("type: Coulomb\nfrictionAngle: 25\nnormalDamping: 0.5");
    EXPECT_EQ(set.frictionAngle, 25.0);
    EXPECT_EQ(set.normalDamping, 0.5);
    EXPECT_FALSE(wallFriction("type: none").coulomb);
}

TEST(WallFriction, DashpotOutsideZeroToOneIsRefused) {
    try {
        wallFriction("type: Coulomb\nnormalDamping: 1.5");
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("boundaryConditions"), std::string::npos) << what;
        EXPECT_NE(what.find("normalDamping"), std::string::npos) << what;
        EXPECT_NE(what.find("[0, 1]"), std::string::npos) << what;
    }
}

TEST(MartinMoyce, PerfectMatchScoresZeroAndShiftIsFound) {
    auto data = readMartinMoyce(test::dataFile("damBreak_MartinMoyce1952_n2.csv"));
    ASSERT_EQ(data.size(), 15u);
    EXPECT_DOUBLE_EQ(data.front().T, 0.41);
    auto exact = scoreFront(data, data);
    EXPECT_NEAR(exact.rmsNoShift, 0.0, 1e-12);
    EXPECT_EQ(exact.points, 12);
    std::vector<FrontPoint> late;
    for (const auto& p : data) late.push_back({p.T + 0.2, p.Z});
    auto s = scoreFront(late, data);
    EXPECT_GT(s.rmsNoShift, 0.03);
    EXPECT_NEAR(s.shift, -0.2, 1e-9);
    EXPECT_LT(s.rmsShifted, 1e-9);
}

} // namespace
