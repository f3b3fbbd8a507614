// Material-point tests of the soil laws and the dilatancy closure, no particles involved: a
// prescribed strain-rate history is integrated as the soil solver does (elastic predictor and
// plastic corrector over dt, Eqs. 27-28, then the return of Bui et al. 2008).

#include "core/Dictionary.h"
#include "core/Registry.h"
#include "models/dilatancy/Dilatancy.h"
#include "models/soil/DruckerPrager.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace tfsph;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::unique_ptr<SoilLaw> law(const std::string& yaml, int dimension = 2) {
    auto l = Registry<SoilLaw>::instance().create(Dictionary::fromString(yaml, "test"));
    l->setDimension(dimension);
    return l;
}

std::string drucker(const std::string& type, double theta, double c, double psi = 0.0) {
    std::string s = fmt::format("type: {}\nE: 1.0e8\nnu: 0.3\nfrictionAngle: {}\ncohesion: {}\n",
                                type, theta, c);
    if (type == "DruckerPragerNonAssociated") s += fmt::format("dilatancyAngle: {}\n", psi);
    return s;
}

struct Point {
    Tensor3 sigma = Tensor3::Zero();
    double plasticStrain = 0.0, plasticDilation = 0.0;
};

/// One step of the solver's update at a material point.
void step(const SoilLaw& l, Point& p, const DeformationRate& d, double dt, double psi = 0.0) {
    const StressRate r = l.rate(p.sigma, d, psi, dt);
    p.sigma += dt * r.rate;
    p.plasticStrain += dt * r.plasticStrain + l.returnToYieldSurface(p.sigma, psi);
    p.plasticDilation += dt * r.plasticDilation;
}

DeformationRate strainRate(const Tensor3& e) {
    return {e, Tensor3::Zero()};
}

/// Compresses along y at `rate` while the lateral stresses (x, and z in 3D) stay at -p0: the
/// lateral strain rate is found each step by secant iteration on a copy of the point.
Point compress(const SoilLaw& l, double p0, double rate, double strain, bool triaxial) {
    Point p;
    p.sigma = -p0 * Tensor3::Identity();
    const double dt = 1e-5;
    const int steps = static_cast<int>(strain / (rate * dt));
    auto lateral = [&](double exx) {
        Tensor3 e = Tensor3::Zero();
        e(0, 0) = exx;
        e(1, 1) = -rate;
        if (triaxial) e(2, 2) = exx;
        return e;
    };
    double guess = 0.3 * rate;
    for (int n = 0; n < steps; ++n) {
        auto residual = [&](double exx) {
            Point trial = p;
            step(l, trial, strainRate(lateral(exx)), dt);
            return trial.sigma(0, 0) + p0;
        };
        double a = guess, b = guess + 0.1 * rate, ra = residual(a), rb = residual(b);
        for (int it = 0; it < 30 && std::abs(rb) > 1e-9 * p0; ++it) {
            const double c = b - rb * (b - a) / (rb - ra);
            a = b, ra = rb, b = c, rb = residual(b);
        }
        guess = b;
        step(l, p, strainRate(lateral(b)), dt);
    }
    return p;
}

/// Major principal stress (compression positive) at Mohr-Coulomb failure for minor stress p0.
double mohrCoulomb(double p0, double theta, double c) {
    const double s = std::sin(theta * kDeg);
    return p0 * (1 + s) / (1 - s) + 2 * c * std::cos(theta * kDeg) / (1 - s);
}

} // namespace

TEST(DruckerPrager, PlaneStrainCoefficientsEq12And13) {
    auto l = law(drucker("DruckerPragerAssociated", 20, 1e4));
    const auto& dp = dynamic_cast<const DruckerPrager&>(*l);
    const double t = std::tan(20 * kDeg), root = std::sqrt(9 + 12 * t * t);
    EXPECT_NEAR(dp.coefficients(0).alpha, t / root, 1e-14);
    EXPECT_NEAR(dp.coefficients(0).k, 3e4 / root, 1e-9);
    // the closure's psi enters as the apparent friction angle theta + psi
    const double t2 = std::tan(25 * kDeg), root2 = std::sqrt(9 + 12 * t2 * t2);
    EXPECT_NEAR(dp.coefficients(5 * kDeg).alpha, t2 / root2, 1e-14);
    EXPECT_EQ(dp.fit(), DruckerPragerFit::planeStrain);
    auto l3 = law(drucker("DruckerPragerAssociated", 20, 1e4), 3);
    EXPECT_EQ(dynamic_cast<const DruckerPrager&>(*l3).fit(), DruckerPragerFit::compression);
}

TEST(DruckerPrager, PureShearReachesTheAnalyticFailureStress) {
    // Isochoric shear at mean stress -p0: with isochoric plastic flow the stress stops at
    // sqrt(J2) = |tau| = k + 3 alpha p0, for cohesion from 0 to 25 kPa.
    for (double c : {0.0, 5e3, 25e3}) {
        auto l = law(drucker("DruckerPragerNonAssociated", 25, c));
        const auto& dp = dynamic_cast<const DruckerPrager&>(*l);
        const double p0 = 1e5, dt = 1e-5;
        Point p;
        p.sigma = -p0 * Tensor3::Identity();
        Tensor3 e = Tensor3::Zero();
        e(0, 1) = e(1, 0) = 0.5;
        double maxF = -1e300;
        for (int n = 0; n < 4000; ++n) {
            step(*l, p, strainRate(e), dt);
            maxF = std::max(maxF, l->yieldFunction(p.sigma, 0.0));
        }
        const auto [alpha, k] = dp.coefficients(0.0);
        EXPECT_NEAR(p.sigma(0, 1), k + 3 * alpha * p0, 1e-6 * p0) << "c = " << c;
        EXPECT_LE(maxF, 1e-9 * p0) << "the stress left the yield surface, c = " << c;
        EXPECT_NEAR(p.sigma.trace(), -3 * p0, 1e-6 * p0) << "psi = 0 must not change volume";
        EXPECT_GT(p.plasticStrain, 0.01);
        EXPECT_NEAR(p.plasticDilation, 0.0, 1e-12);
    }
}

TEST(DruckerPrager, FlowRuleSetsTheSignOfPlasticDilation) {
    // The same isochoric shear: associated flow dilates (3 alpha per unit multiplier), so under
    // the volume constraint the soil's pressure grows; a negative dilatancy angle compacts.
    const double p0 = 1e5, dt = 1e-5;
    Tensor3 e = Tensor3::Zero();
    e(0, 1) = e(1, 0) = 0.5;
    struct Case {
        std::string yaml;
        double sign;
    };
    for (const auto& c : {Case{drucker("DruckerPragerAssociated", 25, 0), 1.0},
                          Case{drucker("DruckerPragerNonAssociated", 25, 0, 10), 1.0},
                          Case{drucker("DruckerPragerNonAssociated", 25, 0, -5), -1.0}}) {
        auto l = law(c.yaml);
        Point p;
        p.sigma = -p0 * Tensor3::Identity();
        for (int n = 0; n < 3000; ++n) step(*l, p, strainRate(e), dt);
        EXPECT_GT(c.sign * p.plasticDilation, 1e-4) << c.yaml;
        EXPECT_LT(c.sign * (p.sigma.trace() + 3 * p0), 0.0) << c.yaml;
        EXPECT_LE(l->yieldFunction(p.sigma, 0.0), 1e-9 * p0);
    }
}

TEST(DruckerPrager, PlaneStrainBiaxialCompressionMatchesMohrCoulomb) {
    // Eqs. 12-13 are the Drucker-Prager cone that coincides with Mohr-Coulomb at plane-strain
    // failure under associated flow (Drucker & Prager 1952).
    for (double theta : {20.0, 30.0})
        for (double c : {0.0, 25e3}) {
            auto l = law(drucker("DruckerPragerAssociated", theta, c));
            const double p0 = 1e5;
            Point p = compress(*l, p0, 1.0, 0.03, false);
            EXPECT_NEAR(-p.sigma(1, 1), mohrCoulomb(p0, theta, c),
                        0.005 * mohrCoulomb(p0, theta, c))
                << "theta " << theta << " c " << c;
            EXPECT_NEAR(p.sigma(0, 0), -p0, 1e-6 * p0);
        }
}

TEST(DruckerPrager, TriaxialCompressionConeMatchesMohrCoulombIn3D) {
    for (const char* type : {"DruckerPragerAssociated", "DruckerPragerNonAssociated"}) {
        auto l = law(drucker(type, 30, 1e4), 3);
        const double p0 = 1e5;
        Point p = compress(*l, p0, 1.0, 0.03, true);
        EXPECT_NEAR(-p.sigma(1, 1), mohrCoulomb(p0, 30, 1e4), 0.005 * mohrCoulomb(p0, 30, 1e4))
            << type;
    }
}

TEST(DruckerPrager, TensionCrackingKeepsTheStressBelowTheApex) {
    // Isotropic stretching of a cohesive soil: the mean stress stops at the apex I1 = k / alpha.
    auto l = law(drucker("DruckerPragerNonAssociated", 20, 25e3));
    const auto [alpha, k] = dynamic_cast<const DruckerPrager&>(*l).coefficients(0.0);
    Point p;
    Tensor3 e = Tensor3::Zero();
    e(0, 0) = e(1, 1) = 1.0;
    for (int n = 0; n < 2000; ++n) {
        step(*l, p, strainRate(e), 1e-5);
        ASSERT_LE(p.sigma.trace(), k / alpha * (1 + 1e-12));
        ASSERT_LE(l->yieldFunction(p.sigma, 0.0), 1e-9 * k);
    }
    EXPECT_NEAR(p.sigma.trace(), k / alpha, 1e-9 * k / alpha);
}

TEST(SoilLaw, JaumannRotationUnderPureSpinPreservesInvariants) {
    // A pre-stressed state spun rigidly by a quarter turn: the stress rotates with the body
    // (R sigma R^T) and its invariants stay, for the elastic law and inside the yield surface.
    for (const char* yaml : {"type: linearElastic\nE: 1.0e8\nnu: 0.3",
                             "type: DruckerPragerAssociated\nE: 1.0e8\nnu: 0.3\n"
                             "frictionAngle: 30\ncohesion: 1.0e5"}) {
        auto l = law(yaml);
        Point p;
        p.sigma << -2e5, 3e4, 0, 3e4, -1e5, 0, 0, 0, -1.2e5;
        const Tensor3 start = p.sigma;
        const double omega = 2.0, angle = M_PI / 2;
        DeformationRate d;
        d.spin(0, 1) = -omega; // v = omega (-y, x): spin_xy = (dvx/dy - dvy/dx) / 2 = -omega
        d.spin(1, 0) = omega;
        const int n = 20000;
        const double dt = angle / omega / n;
        for (int k = 0; k < n; ++k) {
            // Heun's method, so that the check measures the rate, not Euler's drift
            Point mid = p;
            mid.sigma += dt * l->rate(p.sigma, d, 0, dt).rate;
            p.sigma +=
                0.5 * dt * (l->rate(p.sigma, d, 0, dt).rate + l->rate(mid.sigma, d, 0, dt).rate);
        }
        Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Tensor3 expected = R * start * R.transpose();
        EXPECT_LT((p.sigma - expected).norm(), 1e-6 * start.norm()) << yaml;
        Eigen::SelfAdjointEigenSolver<Tensor3> a(start), b(p.sigma);
        EXPECT_LT((a.eigenvalues() - b.eigenvalues()).norm(), 1e-6 * start.norm());
        EXPECT_NEAR(p.sigma.trace(), start.trace(), 1e-6 * start.norm());
    }
}

TEST(PailhaPouliquenDilatancy, Eqs7And8) {
    auto d = Registry<Dilatancy>::instance().create(
        Dictionary::fromString("type: PailhaPouliquen\nphiEq: 0.58", "test"));
    EXPECT_TRUE(d->evolves());
    EXPECT_NEAR(std::tan(d->angle(0.60)), 4.09 * 0.02, 1e-12); // K3 = 4.09 by default
    EXPECT_GT(d->angle(0.60), 0.0);                            // dense: dilates
    EXPECT_LT(d->angle(0.55), 0.0);                            // loose: compacts
    EXPECT_LT(d->volumeFractionRate(0.60, 1.0), 0.0);
    EXPECT_GT(d->volumeFractionRate(0.55, 1.0), 0.0);
    EXPECT_EQ(d->volumeFractionRate(0.60, 0.0), 0.0);
    // Sheared at |gamma dot| = 10 1/s, phi follows the logistic solution of Eq. 7 with Eq. 8:
    // u = phi - phiEq, u(t) = phiEq u0 e / (phiEq + u0 (1 - e)), e = exp(-K3 phiEq |gamma dot| t).
    double phi = 0.60;
    const double dt = 1e-7, t = 0.02, u0 = 0.02;
    for (int n = 0; n < 200000; ++n) phi += dt * d->volumeFractionRate(phi, 10.0);
    const double e = std::exp(-4.09 * 0.58 * 10.0 * t);
    const double expected = 0.58 + 0.58 * u0 * e / (0.58 + u0 * (1 - e));
    EXPECT_GT(phi - 0.58, 0.005) << "not yet relaxed at this time";
    EXPECT_NEAR(phi, expected, 1e-7);
    auto none = Registry<Dilatancy>::instance().create(Dictionary::fromString("type: none", "t"));
    EXPECT_FALSE(none->evolves());
    EXPECT_EQ(none->angle(0.7), 0.0);
}
