// Material-point tests of the soil laws and the dilatancy closure, no particles involved: a
// prescribed strain-rate history is integrated as the soil solver does (elastic predictor and
// plastic corrector over dt, Eqs. 27-28, then the return of Bui et al. 2008).

#include "core/Dictionary.h"
#include "core/Registry.h"
#include "models/dilatancy/Dilatancy.h"
#include "models/soil/DruckerPrager.h"
#include "solvers/Material.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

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
void step(const SoilLaw& l, Point& p, const DeformationRate& d, double dt,
          const SoilState& state = {}) {
    const StressRate r = l.rate(p.sigma, d, state, dt);
    p.sigma += dt * r.rate;
    p.plasticStrain += dt * r.plasticStrain + l.returnToYieldSurface(p.sigma, state);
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
    EXPECT_NEAR(dp.coefficients({}).alpha, t / root, 1e-14);
    EXPECT_NEAR(dp.coefficients({}).k, 3e4 / root, 1e-9);
    // the closure's psi enters as the apparent friction angle theta + psi
    const double t2 = std::tan(25 * kDeg), root2 = std::sqrt(9 + 12 * t2 * t2);
    EXPECT_NEAR(dp.coefficients({5 * kDeg}).alpha, t2 / root2, 1e-14);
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
            maxF = std::max(maxF, l->yieldFunction(p.sigma, {}));
        }
        const auto [alpha, k] = dp.coefficients({});
        EXPECT_NEAR(p.sigma(0, 1), k + 3 * alpha * p0, 1e-6 * p0) << "c = " << c;
        EXPECT_LE(maxF, 1e-9 * p0) << "the stress left the yield surface, c = " << c;
        EXPECT_NEAR(p.sigma.trace(), -3 * p0, 1e-6 * p0) << "psi = 0 must not change volume";
        EXPECT_GT(p.plasticStrain, 0.01);
        EXPECT_NEAR(p.plasticDilation, 0.0, 1e-12);
    }
}

TEST(DruckerPrager, CohesionConventionScalesKByPhiS) {
    // Isochoric shear of a purely cohesive point (frictionAngle 0: k = c, Eq. 13) at phi_s =
    // 0.6: the stored stress phi_s sigma~ yields at sqrt(J2) = k(c) under effectiveStress and at
    // phi_s k(c) under intrinsicStress (c acts on sigma~, c_eff = phi_s c).
    const double c = 1e4, phiS = 0.6, p0 = 1e5, dt = 1e-5;
    Tensor3 e = Tensor3::Zero();
    e(0, 1) = e(1, 0) = 0.5;
    for (const char* type : {"DruckerPragerAssociated", "DruckerPragerNonAssociated"})
        for (const char* convention : {"effectiveStress", "intrinsicStress"}) {
            auto l = law(drucker(type, 0, c) + fmt::format("cohesionConvention: {}\n", convention));
            const auto& dp = dynamic_cast<const DruckerPrager&>(*l);
            const bool intrinsic = std::string(convention) == "intrinsicStress";
            EXPECT_EQ(l->needsSolidFraction(), intrinsic);
            const SoilState state{0.0, phiS};
            const double expected = (intrinsic ? phiS : 1.0) * c;
            EXPECT_NEAR(dp.coefficients(state).k, expected, 1e-9 * c) << type << convention;
            EXPECT_NEAR(dp.coefficients({}).k, c, 1e-9 * c) << "phi_s 1: k(c)";
            Point p;
            p.sigma = -p0 * Tensor3::Identity();
            double maxF = -1e300;
            for (int n = 0; n < 4000; ++n) {
                step(*l, p, strainRate(e), dt, state);
                maxF = std::max(maxF, l->yieldFunction(p.sigma, state));
            }
            EXPECT_NEAR(sqrtJ2(p.sigma), expected, 1e-6 * c) << type << " " << convention;
            EXPECT_LE(maxF, 1e-9 * c) << type << " " << convention;
        }
}

TEST(DruckerPrager, CohesionConventionBadInputNamesTheKey) {
    const std::string bad = test::errorOf(
        [] { law(drucker("DruckerPragerNonAssociated", 0, 1e4) + "cohesionConvention: total\n"); });
    for (const char* word :
         {"test", "cohesionConvention", "total", "effectiveStress", "intrinsicStress"})
        EXPECT_NE(bad.find(word), std::string::npos) << word << " not in: " << bad;
    // intrinsicStress needs phi_s, so the soil's phi0
    const std::string noPhi = test::errorOf([] {
        Registry<Material<2>>::instance().create(
            Dictionary::fromString("material: elastoPlastic\nrho0: 2000\nlaw: {type: "
                                   "DruckerPragerAssociated, E: 1.0e6, nu: 0.3, frictionAngle: "
                                   "0, cohesion: 1000, cohesionConvention: intrinsicStress}",
                                   "caseFile"),
            "material");
    });
    for (const char* word : {"caseFile", "cohesionConvention", "phi0"})
        EXPECT_NE(noPhi.find(word), std::string::npos) << word << " not in: " << noPhi;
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
        EXPECT_LE(l->yieldFunction(p.sigma, {}), 1e-9 * p0);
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
    const auto [alpha, k] = dynamic_cast<const DruckerPrager&>(*l).coefficients({});
    Point p;
    Tensor3 e = Tensor3::Zero();
    e(0, 0) = e(1, 1) = 1.0;
    for (int n = 0; n < 2000; ++n) {
        step(*l, p, strainRate(e), 1e-5);
        ASSERT_LE(p.sigma.trace(), k / alpha * (1 + 1e-12));
        ASSERT_LE(l->yieldFunction(p.sigma, {}), 1e-9 * k);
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
            mid.sigma += dt * l->rate(p.sigma, d, {}, dt).rate;
            p.sigma +=
                0.5 * dt * (l->rate(p.sigma, d, {}, dt).rate + l->rate(mid.sigma, d, {}, dt).rate);
        }
        Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Tensor3 expected = R * start * R.transpose();
        EXPECT_LT((p.sigma - expected).norm(), 1e-6 * start.norm()) << yaml;
        Eigen::SelfAdjointEigenSolver<Tensor3> a(start), b(p.sigma);
        EXPECT_LT((a.eigenvalues() - b.eigenvalues()).norm(), 1e-6 * start.norm());
        EXPECT_NEAR(p.sigma.trace(), start.trace(), 1e-6 * start.norm());
    }
}

TEST(PailhaPouliquenDilatancy, Eq8) {
    auto d = Registry<Dilatancy>::instance().create(
        Dictionary::fromString("type: PailhaPouliquen\nphiEq: 0.58", "test"));
    EXPECT_TRUE(d->active());
    EXPECT_NEAR(std::tan(d->angle(0.60, 0.0, 0.0)), 4.09 * 0.02, 1e-12); // K3 = 4.09 by default
    EXPECT_GT(d->angle(0.60, 0.0, 0.0), 0.0);                            // dense: dilates
    EXPECT_LT(d->angle(0.55, 0.0, 0.0), 0.0);                            // loose: compacts
    EXPECT_EQ(d->angle(0.58, 0.0, 0.0), 0.0);
    auto none = Registry<Dilatancy>::instance().create(Dictionary::fromString("type: none", "t"));
    EXPECT_FALSE(none->active());
    EXPECT_EQ(none->angle(0.7, 0.0, 0.0), 0.0);
}

TEST(PailhaPouliquenDilatancy, TheOverNonlocalWeightIsReadAndBounded) {
    const auto make = [](const std::string& extra) {
        return Registry<Dilatancy>::instance().create(Dictionary::fromString(
            "type: PailhaPouliquen\nphiEq: 0.58\nnonlocalLength: 0.01" + extra, "phaseProperties"));
    };
    EXPECT_EQ(make("")->nonlocalWeight(), 1.0); // the plain average by default
    EXPECT_EQ(make("\nnonlocalWeight: 2")->nonlocalWeight(), 2.0);
    const std::string bounded = test::errorOf([&] { make("\nnonlocalWeight: 0.5"); });
    EXPECT_NE(bounded.find("phaseProperties"), std::string::npos) << bounded;
    EXPECT_NE(bounded.find("nonlocalWeight"), std::string::npos) << bounded;
    EXPECT_NE(bounded.find("[1, 4]"), std::string::npos) << bounded;
    // A weight without a length to weigh is refused, not ignored.
    const std::string lengthless = test::errorOf([] {
        Registry<Dilatancy>::instance().create(Dictionary::fromString(
            "type: PailhaPouliquen\nphiEq: 0.58\nnonlocalWeight: 2", "phaseProperties"));
    });
    EXPECT_NE(lengthless.find("nonlocalLength"), std::string::npos) << lengthless;
}

TEST(PailhaPouliquenDilatancy, TheSteadyStateOfASuspensionFallsWithTheViscousNumber) {
    // phi_eq(J) = phi_eq / (1 + sqrt(J)), J = eta_f gamma dot / p' (Boyer, Guazzelli & Pouliquen
    // 2011), tan(psi) = K3 (phi - phi_eq(J)) bounded above by 1.
    const auto make = [](const std::string& extra) {
        return Registry<Dilatancy>::instance().create(Dictionary::fromString(
            "type: PailhaPouliquen\nphiEq: 0.58" + extra, "phaseProperties"));
    };
    auto d = make("\nfluidViscosity: 1.0e-3");
    EXPECT_EQ(d->fluidViscosity(), 1e-3);
    // J = 1e-3 x 10 / 1 = 0.01: phi_eq(J) = 0.58 / 1.1
    EXPECT_NEAR(std::tan(d->angle(0.55, 10.0, 1.0)), 4.09 * (0.55 - 0.58 / 1.1), 1e-12);
    // J = 1e-3 x 40 / 10 = 0.004
    EXPECT_NEAR(std::tan(d->angle(0.60, 40.0, 10.0)), 4.09 * (0.60 - 0.58 / (1 + std::sqrt(0.004))),
                1e-12);
    // At rest (J = 0) Eq. 8 itself, whatever p'.
    EXPECT_EQ(d->angle(0.55, 0.0, 100.0), std::atan(4.09 * (0.55 - 0.58)));
    EXPECT_EQ(d->angle(0.55, 0.0, 0.0), std::atan(4.09 * (0.55 - 0.58)));
    // A liquefied skeleton (p' = 0, or tension) sheared has no steady packing: it dilates at the
    // bound.
    EXPECT_DOUBLE_EQ(d->angle(0.55, 1.0, 0.0), M_PI / 4);
    EXPECT_DOUBLE_EQ(d->angle(0.55, 1.0, -5.0), M_PI / 4);
    // Faster shear at the same p' dilates more.
    EXPECT_GT(d->angle(0.55, 100.0, 10.0), d->angle(0.55, 1.0, 10.0));
    // Without a fluid viscosity (the default) neither the rate nor p' is read.
    auto plain = make("");
    EXPECT_EQ(plain->fluidViscosity(), 0.0);
    EXPECT_EQ(plain->angle(0.55, 10.0, 1.0), std::atan(4.09 * (0.55 - 0.58)));
    const std::string negative = test::errorOf([&] { make("\nfluidViscosity: -1"); });
    EXPECT_NE(negative.find("phaseProperties"), std::string::npos) << negative;
    EXPECT_NE(negative.find("fluidViscosity"), std::string::npos) << negative;
}

namespace {

constexpr double kK3 = 4.09, kPhiEq = 0.58;

/// A sample sheared at a material point as the soil solver updates it: phi_s follows the
/// skeleton's volume (grains incompressible: d phi_s / dt = -phi_s tr(eps dot)), psi is Eq. 8's
/// of that phi_s. Simple shear v_x = gamma dot y (x and z held); the normal strain rate
/// eps_yy is found each step (secant) so that the total normal stress stays at -sigmaN. Drained,
/// the skeleton carries it all; sealed (undrained), the pore water of bulk modulus Kw takes the
/// pore volume change, dp = -(Kw / phi_l) tr(eps dot) dt, and the effective stress is total + p.
struct ShearSample {
    Point point;
    double phi = 0.0, porePressure = 0.0;
    double shear = 0.0; ///< int |gamma dot| dt, |gamma dot| = sqrt(J2) of the strain rate (Eq. 7)
};

struct ShearTest {
    const SoilLaw& law;
    const Dilatancy& closure;
    double sigmaN = 1e4, rate = 1.0, dt = 1e-5;
    double waterModulus = 0.0; ///< Kw [Pa]; 0: drained

    DeformationRate deformation(double eyy) const {
        DeformationRate d;
        d.strain(0, 1) = d.strain(1, 0) = 0.5 * rate;
        d.strain(1, 1) = eyy;
        d.spin(0, 1) = 0.5 * rate; // spin_xy = (dvx/dy - dvy/dx) / 2
        d.spin(1, 0) = -0.5 * rate;
        return d;
    }

    void advance(ShearSample& s, double eyy) const {
        const DeformationRate d = deformation(eyy);
        // as the solver: the rate of simple shear and the effective mean pressure p'
        const double psi =
            closure.angle(s.phi, 2.0 * sqrtJ2(d.strain), -s.point.sigma.trace() / 3.0);
        step(law, s.point, d, dt, {psi});
        if (waterModulus > 0) s.porePressure -= waterModulus / (1.0 - s.phi) * eyy * dt;
        s.phi -= s.phi * eyy * dt;
        s.shear += sqrtJ2(d.strain) * dt;
    }

    double normalStressError(const ShearSample& s, double eyy) const {
        ShearSample trial = s;
        advance(trial, eyy);
        return trial.point.sigma(1, 1) - trial.porePressure + sigmaN;
    }

    /// Shears `s` until int |gamma dot| dt reaches `shear`; calls `watch(s)` after every step.
    template <class Watch> void run(ShearSample& s, double shear, Watch&& watch) const {
        double guess = 0.0;
        while (s.shear < shear) {
            double a = guess, b = guess + 1e-3 * rate;
            double ra = normalStressError(s, a), rb = normalStressError(s, b);
            for (int it = 0; it < 40 && std::abs(rb) > 1e-10 * sigmaN && rb != ra; ++it) {
                const double c = b - rb * (b - a) / (rb - ra);
                a = b, ra = rb, b = c, rb = normalStressError(s, b);
            }
            guess = b;
            advance(s, b);
            watch(s);
        }
    }
};

ShearSample sample(double phi0, double sigmaN) {
    ShearSample s;
    s.point.sigma = -sigmaN * Tensor3::Identity();
    s.phi = phi0;
    return s;
}

/// Eq. 7 with Eq. 8 against the accumulated shear G: u = phi - phiEq,
/// u(G) = phiEq u0 e / (phiEq + u0 (1 - e)), e = exp(-K3 phiEq G).
double eq7(double phi0, double shear) {
    const double u0 = phi0 - kPhiEq, e = std::exp(-kK3 * kPhiEq * shear);
    return kPhiEq + kPhiEq * u0 * e / (kPhiEq + u0 * (1.0 - e));
}

std::unique_ptr<Dilatancy> closure() {
    return Registry<Dilatancy>::instance().create(Dictionary::fromString(
        fmt::format("type: PailhaPouliquen\nK3: {}\nphiEq: {}", kK3, kPhiEq), "test"));
}

std::string criticalStateLaw(const std::string& potential) {
    return drucker("DruckerPragerNonAssociated", 20, 0) +
           fmt::format("plasticPotential: {}\n", potential);
}

} // namespace

TEST(CriticalState, DrainedSimpleShearReachesPhiEqAtTheRateOfEq7) {
    // Loose (0.55) and dense (0.60) samples at sigma_n = 10 kPa: phi_s follows Eq. 7 within 5 %
    // of its initial distance from phi_eq, is within 0.002 of phi_eq once int |gamma dot| dt =
    // 5 / K3, and stays there; psi -> 0 and tau / sigma_n -> 3 alpha(theta), the critical-state
    // ratio of the plane-strain fit (Eqs. 12-13 with c = 0: tan(theta) / sqrt(1 + 4 tan^2 theta
    // / 3) = 0.3356 at theta = 20 deg, against tan(theta) = 0.364 of Mohr-Coulomb).
    auto l = law(criticalStateLaw("criticalState"));
    auto d = closure();
    const ShearTest test{*l, *d};
    const double t = std::tan(20 * kDeg), ratio = 3 * t / std::sqrt(9 + 12 * t * t);
    for (double phi0 : {0.55, 0.60}) {
        ShearSample s = sample(phi0, test.sigmaN);
        double worst = 0.0;
        test.run(s, 5.0 / kK3, [&](const ShearSample& now) {
            worst = std::max(worst, std::abs(now.phi - eq7(phi0, now.shear)));
        });
        EXPECT_LT(worst, 0.05 * std::abs(phi0 - kPhiEq)) << "phi0 " << phi0;
        const double atFive = std::abs(s.phi - kPhiEq);
        EXPECT_LT(atFive, 0.002) << "phi0 " << phi0;
        double farthest = 0.0;
        test.run(s, 10.0 / kK3, [&](const ShearSample& now) {
            farthest = std::max(farthest, std::abs(now.phi - kPhiEq));
        });
        EXPECT_LT(farthest, 0.002) << "it must stop at phi_eq, phi0 " << phi0;
        EXPECT_LT(std::abs(d->angle(s.phi, 0.0, 0.0)), 0.05 * kDeg) << "phi0 " << phi0;
        EXPECT_NEAR(s.point.sigma(0, 1) / test.sigmaN, ratio, 0.005 * ratio) << "phi0 " << phi0;
        EXPECT_NEAR(s.point.sigma(1, 1), -test.sigmaN, 1e-6 * test.sigmaN);
        std::printf("drained, phi0 %.2f: |phi - phiEq| %.2e at 5/K3 (Eq. 7 within %.2f %%), "
                    "tau/sigma_n %.4f (3 alpha %.4f)\n",
                    phi0, atFive, 100 * worst / std::abs(phi0 - kPhiEq),
                    s.point.sigma(0, 1) / test.sigmaN, ratio);
    }
}

TEST(CriticalState, SeedPaperEq16DilatesEighteenTimesFasterThanEq7) {
    // The printed potential (beta = 3 sin psi) against Eq. 7: at the first plastic steps of the
    // drained shear the dilation rate tr(eps dot) / |gamma dot| is 18 cos(psi) tan(psi) instead
    // of tan(psi): the two equations of the paper are not consistent.
    auto d = closure();
    for (const char* potential : {"criticalState", "seedPaperEq16"}) {
        auto l = law(criticalStateLaw(potential));
        const ShearTest test{*l, *d};
        ShearSample s = sample(0.60, test.sigmaN);
        test.run(s, 0.005, [](const ShearSample&) {});
        const double before = s.phi, gamma = s.shear;
        test.run(s, 0.01, [](const ShearSample&) {});
        const double dilation = -std::log(s.phi / before) / (s.shear - gamma);
        const double psi = d->angle(0.5 * (s.phi + before), 0.0, 0.0);
        const double expected = std::string(potential) == "seedPaperEq16"
                                    ? 18 * std::cos(psi) * std::tan(psi)
                                    : std::tan(psi);
        EXPECT_NEAR(dilation, expected, 0.03 * expected) << potential;
    }
}

TEST(CriticalState, UndrainedShearPorePressureRisesLooseFallsDense) {
    // The same samples sealed, pore water at c0 = 20 m/s (Kw = 4e5 Pa): the loose skeleton
    // tries to compact and squeezes the water (p rises, the effective stress falls), the dense
    // one tries to dilate and sucks (p falls, the effective stress grows).
    auto l = law(criticalStateLaw("criticalState"));
    auto d = closure();
    ShearTest test{*l, *d};
    test.waterModulus = 1000.0 * 20.0 * 20.0;
    for (double phi0 : {0.55, 0.60}) {
        ShearSample s = sample(phi0, test.sigmaN);
        test.run(s, 1.0 / kK3, [](const ShearSample&) {});
        const double sign = phi0 < kPhiEq ? 1.0 : -1.0;
        EXPECT_GT(sign * s.porePressure, 0.05 * test.sigmaN) << "phi0 " << phi0;
        EXPECT_GT(sign * (s.phi - phi0), 0.0) << "it compacts (loose) or dilates (dense)";
        EXPECT_LT(std::abs(s.phi - phi0), 0.5 * std::abs(phi0 - kPhiEq)) << "phi0 " << phi0;
        std::printf("undrained, phi0 %.2f: excess pore pressure %.4g Pa, phi %.4f\n", phi0,
                    s.porePressure, s.phi);
    }
}

TEST(CriticalState, SealedLooseShearStopsLiquefyingAtTheSuspensionsPressure) {
    // A sealed loose sample (phi0 0.55) sheared at gamma dot = 1/s: on Eq. 8 alone its skeleton
    // keeps trying to compact and the pore water takes the load until the effective pressure is
    // all but gone (static liquefaction). On phi_eq(J) with eta_f = 1 Pa s the compaction stops
    // where phi = phi_eq(J): p' = eta_f gamma dot / J*, J* = (phi_eq / phi - 1)^2 (530 Pa at
    // the phi = 0.556 to which the pore water's compression lets the sample compact).
    auto l = law(criticalStateLaw("criticalState"));
    auto rateIndependent = closure();
    auto suspension = Registry<Dilatancy>::instance().create(Dictionary::fromString(
        fmt::format("type: PailhaPouliquen\nK3: {}\nphiEq: {}\nfluidViscosity: 1", kK3, kPhiEq),
        "test"));
    const auto shear = [&](const Dilatancy& d) {
        ShearTest test{*l, d};
        test.waterModulus = 1000.0 * 20.0 * 20.0;
        ShearSample s = sample(0.55, test.sigmaN);
        test.run(s, 3.0 / kK3, [](const ShearSample&) {});
        return s;
    };
    const ShearSample liquefied = shear(*rateIndependent);
    const ShearSample held = shear(*suspension);
    const double pLiquefied = -liquefied.point.sigma.trace() / 3.0;
    const double pHeld = -held.point.sigma.trace() / 3.0;
    const double etaRate = 1.0 * 1.0; // eta_f [Pa s] x the test's gamma dot [1/s]
    const double root = kPhiEq / held.phi - 1.0, expected = etaRate / (root * root);
    EXPECT_LT(pLiquefied, 0.01 * 1e4) << "Eq. 8 alone liquefies the sealed loose sample";
    EXPECT_NEAR(pHeld, expected, 0.02 * expected);
    std::printf("sealed loose shear to 3/K3: p' %.4g Pa on Eq. 8, %.4g Pa on phi_eq(J) "
                "(eta_f gamma dot / J* = %.4g Pa at phi %.4f)\n",
                pLiquefied, pHeld, expected, held.phi);
}

TEST(CriticalState, ClosureNeedsAStableDilatingLaw) {
    // Bad input: a closure on a law that cannot dilate by it, or a packing so far from phi_eq
    // that psi passes 45 deg, is refused at the case's key.
    auto make = [](const std::string& law, double phi0, double K3) {
        const std::string yaml =
            fmt::format("material: elastoPlastic\nrho0: 1500\nphi0: {}\nlaw: {}\n"
                        "dilatancy: {{type: PailhaPouliquen, K3: {}, phiEq: 0.58}}",
                        phi0, law, K3);
        return Registry<Material<2>>::instance().create(Dictionary::fromString(yaml, "caseFile"),
                                                        "material");
    };
    const std::string dp = "{type: DruckerPragerNonAssociated, E: 1.0e6, nu: 0.3, "
                           "frictionAngle: 20}";
    EXPECT_NO_THROW(make(dp, 0.55, 4.09));
    auto message = [&](const std::string& law, double phi0, double K3) {
        return test::errorOf([&] { make(law, phi0, K3); });
    };
    const std::string steep = message(dp, 0.40, 10.0);
    EXPECT_NE(steep.find("caseFile"), std::string::npos) << steep;
    EXPECT_NE(steep.find("K3"), std::string::npos) << steep;
    EXPECT_NE(steep.find("45 deg"), std::string::npos) << steep;
    const std::string associated = message(
        "{type: DruckerPragerAssociated, E: 1.0e6, nu: 0.3, frictionAngle: 20}", 0.55, 4.09);
    EXPECT_NE(associated.find("DruckerPragerNonAssociated"), std::string::npos) << associated;
    EXPECT_NE(associated.find("type"), std::string::npos) << associated;
    const std::string removed = message("{type: DruckerPragerNonAssociated, E: 1.0e6, nu: 0.3, "
                                        "frictionAngle: 20, potentialFromClosure: false}",
                                        0.55, 4.09);
    EXPECT_NE(removed.find("potentialFromClosure"), std::string::npos) << removed;
    EXPECT_NE(removed.find("plasticPotential"), std::string::npos) << removed;
    const std::string soft = message(
        "{type: DruckerPragerNonAssociated, E: 1.0e6, nu: 0.49, frictionAngle: 40}", 0.40, 1.0);
    EXPECT_NE(soft.find("modulus"), std::string::npos) << soft;
}
