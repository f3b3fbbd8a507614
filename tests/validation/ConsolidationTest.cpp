// One-dimensional consolidation of a saturated elastic column under its own weight (issue 10,
// validation 3; seed paper Eqs. 1-8, 18-24; derivation in docs/validation.md, "Consolidation").
//
// The column: a linear elastic soil layer H = 0.3 m (E 1 MPa, nu 0.3, rho~_s 2700 kg/m^3,
// phi_s0 0.6) under 0.06 m of clear water, periodic sides, on an impermeable floor (dynamic
// wall), drained at its top; the water weakly compressible (linear EOS, c0 = 20 m/s, no
// density diffusion). Loaded at t = 0 by its buoyant weight gamma' = phi_s (rho~_s - rho~_w) g,
// the total stress rises by dsigma(z) = gamma' (H - z) (z from the floor).
// Reference: Biot's storage with incompressible grains and compressible water,
// (m_v + phi_l / K_w) du/dt = k / gamma_w d2u/dz2 with m_v = 1 / M (plane strain constrained
// modulus M = E (1 - nu) / ((1 + nu) (1 - 2 nu))), K_w = rho~_w c0^2: the undrained response
// puts u = B dsigma into the pore water, B = m_v / (m_v + phi_l / K_w) = 0.43, which diffuses
// with c_v = k / (gamma_w (m_v + phi_l / K_w)): u(z, t) = sum_n 2 B gamma' H / M_n^2
// cos(M_n z / H) exp(-M_n^2 c_v t / H^2), M_n = (2n + 1) pi / 2; the settlement of the top
// s(t) = m_v int_0^H (dsigma - u) dz.
//
// - Series: the series against an explicit finite-difference solution of the same diffusion
//   problem (1e-3 of the initial excess, 1e-3 of the final settlement).
// - Undrained response (the storage, B): the soil from zero effective stress, the water
//   hydrostatic, k = 2e-4 m/s (T = 0.0065 at 0.05 s: no drainage at mid-depth), the soil
//   damped (400 /s) so that the undrained wave dies; dx = 10 mm, the default kernel. Metric: the
//   mean over 0.04-0.06 s of the excess pore pressure p - p_hyd(y) of the water particles within dx
//   of mid-depth, and of the soil's -sigma'_yy there, against the series (u) and dsigma - u.
//   Tolerance 5 % of B dsigma and of (1 - B) dsigma at mid-depth (B = 1, water without storage,
//   is 134 % off; twice its compressibility 36 %).
// - Consolidation (c_v, the settlement): k = 2e-3 m/s (H^2 / c_v = 0.77 s), started from the
//   undrained state the sudden load reaches at t = 0+ (u = B dsigma in the water and the
//   floor's wall particles, sigma'_yy = -(1 - B) dsigma, sigma'_xx = sigma'_zz = nu / (1 - nu)
//   sigma'_yy in the soil); undamped: the sudden load itself excites an undrained wave as large
//   as u (period 4 H / c_u = 0.035 s) that nothing in the model damps, and damping the soil
//   instead drains the column while it loads. Cubic spline, h = 2 dx, dx = 5 mm, and the
//   default kernel (Wendland C2, h = 1.5 dx) at the same resolution, whose lattice error the
//   normalised Eq. 23 removes (the paper's sum turns the water particles' flow through the
//   soil's lattice into pressure: -10 %).
//   Metric: at t = 0.06, 0.1, 0.2, 0.3, 0.4, 0.55 s (T = 0.08-0.71)
//   the mid-depth excess pore pressure and the consolidation settlement (the mean displacement
//   of the top row of soil particles from the start, s(t) - s(0+)), each averaged over 0.04 s
//   about the time (the residual undrained wave), against the series averaged over the same
//   samples. Tolerance 5 % of the initial mid-depth excess B dsigma(H/2) and of the final
//   consolidation settlement B s_final.
// The test writes consolidation.csv (history) and profiles.csv (u(y) at the comparison times)
// into its scratch directory; tests/validation/plotConsolidation.py plots them.

#include "io/Case.h"
#include "solvers/Scene.h"
#include "solvers/materials/ElastoPlastic.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>

using namespace tfsph;

namespace {

constexpr double kG = 9.81, kRhoW = 1000.0, kRhoS = 2700.0, kPhi = 0.6, kC0 = 20.0;
constexpr double kE = 1.0e6, kNu = 0.3, kHs = 0.3, kHw = 0.36;

/// The poroelastic reference of the column for a hydraulic conductivity k.
struct Poroelastic {
    double k, mv, rhoTilde, Kw, phiL, B, cv, gamma;

    explicit Poroelastic(double conductivity) : k(conductivity) {
        const double M = kE * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu)); // plane strain
        mv = 1 / M;
        // The water's intrinsic density and bulk modulus at mid-depth (linear EOS:
        // K_w = rho~ dp/drho~ = rho~ c0^2, 0.5 % above rho0 c0^2).
        rhoTilde = kRhoW + hydrostatic(0.5 * kHs) / (kC0 * kC0);
        Kw = rhoTilde * kC0 * kC0;
        phiL = 1 - kPhi;
        B = mv / (mv + phiL / Kw);
        cv = k / (rhoTilde * kG * (mv + phiL / Kw));
        gamma = kPhi * (kRhoS - rhoTilde) * kG;
    }
    /// The hydrostatic pressure of the linear EOS, dp/dy = -(rho0 + p / c0^2) g, below the
    /// free surface H_w.
    static double hydrostatic(double y) {
        const double c2 = kC0 * kC0;
        return kRhoW * c2 * std::expm1(kG * (kHw - y) / c2);
    }
    double loadIncrement(double z) const { return gamma * (kHs - z); }
    double timeFactor(double t) const { return cv * t / (kHs * kHs); }
    /// The excess pore pressure u(z, t), z from the floor.
    double excess(double z, double t) const {
        double u = 0;
        for (int n = 0; n < 400; ++n) {
            const double m = (2 * n + 1) * M_PI / 2;
            u += 2 * B * gamma * kHs / (m * m) * std::cos(m * z / kHs) *
                 std::exp(-m * m * timeFactor(t));
        }
        return u;
    }
    /// The final settlement m_v gamma' H^2 / 2.
    double finalSettlement() const { return mv * gamma * kHs * kHs / 2; }
    /// The settlement of the top from the unloaded state, m_v int (dsigma - u) dz.
    double settlement(double t) const {
        double sum = 0;
        for (int n = 0; n < 400; ++n) {
            const double m = (2 * n + 1) * M_PI / 2;
            sum += 4 * (n % 2 ? -1 : 1) / (m * m * m) * std::exp(-m * m * timeFactor(t));
        }
        return finalSettlement() * (1 - B * sum);
    }
    /// The settlement from the undrained state, s(t) - s(0+), s(0+) = (1 - B) s_final.
    double consolidationSettlement(double t) const {
        return settlement(t) - (1 - B) * finalSettlement();
    }
};

struct Schemes {
    double dx, k, damping;
    std::string kernel;
    double hdx;
    std::string floor = "dynamic"; ///< the floor's boundary condition
};

/// The column: soil 0-H_s, water 0-H_w, periodic in x over at least 3 kernel supports, a
/// floor of 4 wall layers (a kernel support at h = 2 dx).
std::string column(const std::string& name, const Schemes& c) {
    const std::string dir = test::scratchDir(name);
    const double width = std::ceil(6 * c.hdx + 0.5) * c.dx, floor = -4 * c.dx;
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 1\nwriteInterval: 1\n");
    test::writeFile(
        dir, "system/sphSchemes",
        fmt::format("kernel: {{type: {}}}\nhdx: {}\nphases:\n"
                    "  water:\n    densityDiffusion: {{type: none}}\n"
                    "  soil:\n    artificialViscosity: {{type: Monaghan, alpha: 0.1}}\n",
                    c.kernel, c.hdx));
    test::writeFile(
        dir, "constant/phaseProperties",
        fmt::format("gravity: [0, -{}]\nphases:\n"
                    "  water:\n    material: weaklyCompressible\n    rho0: {}\n    c0: {}\n"
                    "    eos: {{type: linear}}\n"
                    "  soil:\n    material: elastoPlastic\n    rho0: {}\n    phi0: {}\n"
                    "    dampingCoefficient: {}\n"
                    "    law: {{type: linearElastic, E: {}, nu: {}}}\n"
                    "interactions:\n  mixture:\n    type: twoFluidMixture\n"
                    "    phases: [water, soil]\n"
                    "    drag: {{type: Darcy, hydraulicConductivity: {}}}\n",
                    kG, kRhoW, kC0, kPhi * kRhoS, kPhi, c.damping, kE, kNu, c.k));
    test::writeFile(
        dir, "constant/geometry",
        fmt::format("dimension: 2\nparticleSpacing: {}\ndomain: {{min: [0, {}], max: [{}, {}]}}\n"
                    "blocks:\n"
                    "  - {{name: water, phase: water, shape: box, min: [0, 0], max: [{}, {}]}}\n"
                    "  - {{name: soil, phase: soil, shape: box, min: [0, 0], max: [{}, {}]}}\n"
                    "walls:\n  - {{name: floor, shape: box, min: [0, {}], max: [{}, 0]}}\n",
                    c.dx, floor, width, kHw + 0.05, width, kHw, width, kHs, floor, width));
    test::writeFile(dir, "constant/boundaryConditions",
                    fmt::format("periodic: [x]\nfloor: {{type: {}, noSlip: false}}\n", c.floor));
    return dir;
}

/// The undrained state of the loaded column (t = 0+): the water and the floor's wall particles
/// at p_hyd + B dsigma (density phi_l (rho0 + p / c0^2), mass consistent with V = dx^2, as the
/// hydrostatic start), the soil at sigma'_yy = -(1 - B) dsigma and K0 = nu / (1 - nu) laterally.
void startUndrained(Scene<2>& s, const Poroelastic& ref) {
    const double volume = s.dx() * s.dx();
    auto pressurise = [&](ParticleSet<2>& set) {
        auto& rho = set.scalar("density");
        auto& m = set.scalar("mass");
        const auto& phi = set.scalar("liquidFraction");
        for (std::size_t a = 0; a < set.size(); ++a) {
            const double y = set.position()[a][1];
            const double u = y < kHs ? ref.B * ref.loadIncrement(std::max(y, 0.0)) : 0.0;
            rho[a] = phi[a] * (kRhoW + (Poroelastic::hydrostatic(y) + u) / (kC0 * kC0));
            m[a] = rho[a] * volume;
        }
    };
    pressurise(s.phase(0));
    for (auto& w : s.walls()) pressurise(w);
    auto& soil = s.phase(1);
    const double K0 = kNu / (1 - kNu);
    for (std::size_t i = 0; i < soil.size(); ++i) {
        const double sv = -(1 - ref.B) * ref.loadIncrement(soil.position()[i][1]);
        soil.scalar("stress_yy")[i] = sv;
        soil.scalar("stress_xx")[i] = K0 * sv;
        soil.scalar("stress_zz")[i] = K0 * sv;
    }
    s.stateChanged();
}

/// What the test reads of the column.
class Probe {
public:
    explicit Probe(const Scene<2>& s) : dx_(s.dx()) {
        const auto& soil = s.phase(1);
        for (std::size_t i = 0; i < soil.size(); ++i)
            if (soil.position()[i][1] > kHs - dx_) {
                top_.insert(soil.id()[i]);
                top0_ += soil.position()[i][1];
            }
        top0_ /= static_cast<double>(top_.size());
    }
    /// The mean excess pore pressure p - p_hyd(y) of the water particles within dx of
    /// mid-depth [Pa].
    double midExcess(const Scene<2>& s) const {
        const auto& w = s.phase(0);
        double sum = 0;
        int n = 0;
        for (std::size_t a = 0; a < w.size(); ++a) {
            const double y = w.position()[a][1];
            if (std::abs(y - 0.5 * kHs) >= dx_) continue;
            sum += w.scalar("pressure")[a] - Poroelastic::hydrostatic(y);
            ++n;
        }
        return sum / n;
    }
    /// The mean vertical effective stress -sigma'_yy of the soil within dx of mid-depth [Pa].
    double midEffectiveStress(const Scene<2>& s) const {
        const auto& soil = s.phase(1);
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < soil.size(); ++i)
            if (std::abs(soil.position()[i][1] - 0.5 * kHs) < dx_) {
                sum -= soilStress<2>(soil, i)(1, 1);
                ++n;
            }
        return sum / n;
    }
    /// The mean downward displacement of the top row of soil particles from the start [m].
    double settlement(const Scene<2>& s) const {
        const auto& soil = s.phase(1);
        double y = 0;
        for (std::size_t i = 0; i < soil.size(); ++i)
            if (top_.count(soil.id()[i])) y += soil.position()[i][1];
        return top0_ - y / static_cast<double>(top_.size());
    }
    /// Row means of the floor's excess pore pressure p - p_hyd(y), from its top row down [Pa].
    static std::vector<double> floorRows(const Scene<2>& s) {
        std::map<long, std::pair<double, int>> rows;
        const auto& w = s.walls()[0];
        for (std::size_t i = 0; i < w.size(); ++i) {
            const double y = w.position()[i][1];
            auto& r = rows[-std::lround(y / s.dx() - 0.5)];
            r.first += w.scalar("pressure")[i] - Poroelastic::hydrostatic(y);
            r.second += 1;
        }
        std::vector<double> out;
        for (const auto& [row, r] : rows) out.push_back(r.first / r.second);
        return out;
    }
    /// Layer means (rows of dx) of the water's excess pore pressure inside the soil.
    std::map<long, double> profile(const Scene<2>& s) const {
        std::map<long, std::pair<double, int>> rows;
        const auto& w = s.phase(0);
        for (std::size_t a = 0; a < w.size(); ++a) {
            const double y = w.position()[a][1];
            if (y > kHs) continue;
            auto& r = rows[std::lround(y / dx_ - 0.5)];
            r.first += w.scalar("pressure")[a] - Poroelastic::hydrostatic(y);
            r.second += 1;
        }
        std::map<long, double> out;
        for (const auto& [row, r] : rows) out[row] = r.first / r.second;
        return out;
    }

private:
    double dx_, top0_ = 0;
    std::set<Index> top_;
};

void runTo(Scene<2>& s, double end) {
    double t = s.time();
    while (t < end - 1e-12) t += s.advance(end - t);
}

TEST(Consolidation, SeriesSolutionMatchesAFiniteDifferenceSolution) {
    const Poroelastic ref(2e-3);
    // Cell-centred explicit scheme on du/dt = c_v d2u/dz2: no flux at the floor, u = 0 at H.
    const int n = 300;
    const double dz = kHs / n, dt = 0.4 * dz * dz / ref.cv;
    std::vector<double> u(n), next(n);
    for (int i = 0; i < n; ++i) u[i] = ref.B * ref.loadIncrement((i + 0.5) * dz);
    double t = 0;
    for (double target : {0.05, 0.3, 0.6}) {
        while (t < target - 1e-12) {
            const double step = std::min(dt, target - t), r = ref.cv * step / (dz * dz);
            for (int i = 0; i < n; ++i) {
                const double below = i == 0 ? u[0] : u[i - 1];
                const double above = i == n - 1 ? -u[n - 1] : u[i + 1];
                next[i] = u[i] + r * (below - 2 * u[i] + above);
            }
            u.swap(next);
            t += step;
        }
        double dsigmaMinusU = 0;
        for (int i = 0; i < n; ++i) dsigmaMinusU += (ref.loadIncrement((i + 0.5) * dz) - u[i]) * dz;
        const double mid = 0.5 * (u[n / 2 - 1] + u[n / 2]);
        const double u0 = ref.B * ref.loadIncrement(0.5 * kHs);
        EXPECT_NEAR(mid, ref.excess(0.5 * kHs, t), 1e-3 * u0) << "t " << t;
        EXPECT_NEAR(ref.mv * dsigmaMinusU, ref.settlement(t), 1e-3 * ref.finalSettlement())
            << "t " << t;
    }
    // The series at t = 0 is the undrained state, B dsigma (slowest at the floor's kink).
    EXPECT_NEAR(ref.excess(0.5 * kHs, 0), ref.B * ref.loadIncrement(0.5 * kHs), 1e-3);
    EXPECT_NEAR(ref.settlement(0), (1 - ref.B) * ref.finalSettlement(), 1e-12);
    EXPECT_GT(ref.B, 0.3);
    EXPECT_LT(ref.B, 0.7);
}

/// The undrained response on a floor of the given condition: mean excess and effective stress
/// at mid-depth over 0.04-0.06 s within 5 % (the storage, B); returns the top settlement's error
/// against the series [% of the series].
double checkUndrained(const std::string& name, const std::string& floor) {
    const Schemes schemes{0.01, 2e-4, 400, "WendlandC2", 1.5, floor};
    const Poroelastic ref(schemes.k);
    Case c(column(name, schemes));
    Scene<2> s(c);
    const Probe probe(s);
    runTo(s, 0.04);
    double u = 0, sigma = 0, uRef = 0, settle = 0, settleRef = 0;
    int n = 0;
    for (int k = 0; k <= 8; ++k, ++n) {
        const double t = 0.04 + 0.0025 * k;
        runTo(s, t);
        u += probe.midExcess(s);
        sigma += probe.midEffectiveStress(s);
        uRef += ref.excess(0.5 * kHs, t);
        settle += probe.settlement(s);
        settleRef += ref.settlement(t);
    }
    u /= n, sigma /= n, uRef /= n, settle /= n, settleRef /= n;
    const double dsigma = ref.loadIncrement(0.5 * kHs);
    std::printf(
        "undrained response (%s floor), mean over 0.04-0.06 s (T = %.4f): mid-depth excess %.1f Pa "
        "against %.1f Pa (B %.4f: %.2f %%; measured u / dsigma %.4f), -sigma'_yy %.1f Pa "
        "against %.1f Pa (%.2f %%); top settlement %.4g mm against %.4g mm (%.2f %%)\n",
        floor.c_str(), ref.timeFactor(0.05), u, uRef, ref.B, 100 * (u - uRef) / (ref.B * dsigma),
        u / dsigma, sigma, dsigma - uRef, 100 * (sigma - dsigma + uRef) / ((1 - ref.B) * dsigma),
        1e3 * settle, 1e3 * settleRef, 100 * (settle / settleRef - 1));
    EXPECT_NEAR(u, uRef, 0.05 * ref.B * dsigma);
    EXPECT_NEAR(sigma, dsigma - uRef, 0.05 * (1 - ref.B) * dsigma);
    return 100 * (settle / settleRef - 1);
}

// The dynamic floor drains: its wall particles start hydrostatic, and the water next to them
// flows into their continuity as the load compresses it (the settlement +5 %, not checked).
TEST(Consolidation, UndrainedResponseOfTheSuddenSelfWeightLoad) {
    checkUndrained("consolidationUndrained", "dynamic");
}

// An Adami floor carries the pore pressure extrapolated from the water above it, so the water
// does not drain into it. Tolerance on the top settlement 4 % of the series (measured +3.0 %; the
// dynamic floor +5.2 %).
TEST(Consolidation, UndrainedResponseOnAnAdamiFloor) {
    EXPECT_NEAR(checkUndrained("consolidationUndrainedAdami", "adami"), 0.0, 4.0);
}

struct Comparison {
    double t, u, uRef, s, sRef;
    std::vector<double> samples; ///< the times averaged
};

/// The consolidation from the undrained state: window means about `times` (0.04 s, samples
/// every 0.0025 s) of the mid-depth excess and the consolidation settlement, and the series
/// over the same samples; writes consolidation.csv and profiles.csv into the case directory.
struct Consolidation {
    std::vector<Comparison> rows;
    std::vector<double> floor; ///< the floor's row means of the excess at the end, top row first
    double water = 0;          ///< the excess of the water's lowest row at the end
};

Consolidation consolidate(const std::string& name, const Schemes& schemes,
                          const std::vector<double>& times) {
    const Poroelastic ref(schemes.k);
    const std::string dir = column(name, schemes);
    Case c(dir);
    Scene<2> s(c);
    startUndrained(s, ref);
    const Probe probe(s);
    std::ofstream history(dir + "/consolidation.csv"), profiles(dir + "/profiles.csv");
    history << "t,u,uSeries,s,sSeries\n";
    profiles << "t,y,u,uSeries\n";
    constexpr double every = 0.0025, window = 0.04;
    std::vector<Comparison> out;
    for (double tc : times) out.push_back({tc, 0, 0, 0, 0, {}});
    std::vector<int> count(times.size(), 0);
    const long last = std::lround((times.back() + 0.5 * window) / every);
    for (long k = 1; k < last; ++k) {
        const double t = k * every;
        runTo(s, t);
        const double u = probe.midExcess(s), settle = probe.settlement(s);
        const double uRef = ref.excess(0.5 * kHs, t), sRef = ref.consolidationSettlement(t);
        history << t << "," << u << "," << uRef << "," << settle << "," << sRef << "\n";
        for (std::size_t j = 0; j < times.size(); ++j) {
            if (std::abs(t - times[j]) < 0.5 * every)
                for (const auto& [row, p] : probe.profile(s)) {
                    const double y = (row + 0.5) * s.dx();
                    profiles << t << "," << y << "," << p << "," << ref.excess(y, t) << "\n";
                }
            if (t < times[j] - 0.5 * window - 1e-9 || t >= times[j] + 0.5 * window - 1e-9) continue;
            out[j].u += u, out[j].uRef += uRef, out[j].s += settle, out[j].sRef += sRef;
            out[j].samples.push_back(t);
            ++count[j];
        }
    }
    for (std::size_t j = 0; j < times.size(); ++j) {
        out[j].u /= count[j], out[j].uRef /= count[j];
        out[j].s /= count[j], out[j].sRef /= count[j];
    }
    return {out, Probe::floorRows(s), probe.profile(s).begin()->second};
}

/// `floorFollows`: the floor's rows that the water reaches (within the kernel support 2h of its
/// lowest row) carry its lowest row's excess at the end, within 10 % of B dsigma(H/2).
void checkConsolidation(const std::string& name, const Schemes& schemes,
                        bool floorFollows = false) {
    const Poroelastic ref(schemes.k);
    const auto start = std::chrono::steady_clock::now();
    const Consolidation run = consolidate(name, schemes, {0.06, 0.1, 0.2, 0.3, 0.4, 0.55});
    const auto& rows = run.rows;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double u0 = ref.B * ref.loadIncrement(0.5 * kHs), s1 = ref.B * ref.finalSettlement();
    std::printf("consolidation (%s, h = %g dx, dx = %g m): B %.4f, c_v %.4g m^2/s, H^2 / c_v "
                "%.3f s, u0(H/2) %.1f Pa, B s_final %.4g mm; %.1f s wall\n",
                schemes.kernel.c_str(), schemes.hdx, schemes.dx, ref.B, ref.cv, kHs * kHs / ref.cv,
                u0, 1e3 * s1, seconds);
    for (const auto& r : rows) {
        std::printf("  t %.2f s (T %.3f): u(H/2) %.1f Pa against %.1f Pa (%+.2f %% of u0); "
                    "settlement %.4f mm against %.4f mm (%+.2f %% of B s_final)\n",
                    r.t, ref.timeFactor(r.t), r.u, r.uRef, 100 * (r.u - r.uRef) / u0, 1e3 * r.s,
                    1e3 * r.sRef, 100 * (r.s - r.sRef) / s1);
        EXPECT_NEAR(r.u, r.uRef, 0.05 * u0) << "t " << r.t;
        EXPECT_NEAR(r.s, r.sRef, 0.05 * s1) << "t " << r.t;
    }
    // Information: the c_v that fits the window means best (least squares, steps of 0.5 %).
    auto fit = [&](bool settlement) {
        double best = 0, bestError = std::numeric_limits<double>::infinity();
        for (double f = 0.5; f <= 1.5; f += 0.005) {
            Poroelastic scaled = ref;
            scaled.cv *= f;
            double error = 0;
            for (const auto& r : rows) {
                double mean = 0;
                for (double t : r.samples)
                    mean += settlement ? scaled.consolidationSettlement(t)
                                       : scaled.excess(0.5 * kHs, t);
                mean /= static_cast<double>(r.samples.size());
                error += std::pow(mean - (settlement ? r.s : r.u), 2);
            }
            if (error < bestError) bestError = error, best = f;
        }
        return best;
    };
    std::printf("  best-fit c_v / c_v: %.3f from u(H/2), %.3f from the settlement\n", fit(false),
                fit(true));
    // Wall rows at (k + 1/2) dx below the floor, the water's lowest at dx / 2: k + 1 < 2h / dx.
    const auto reached = static_cast<std::size_t>(std::ceil(2 * schemes.hdx) - 1);
    std::printf("  at the end: the water's lowest row %.1f Pa; the floor's rows from the top",
                run.water);
    for (std::size_t k = 0; k < reached; ++k) std::printf(" %.1f", run.floor[k]);
    std::printf(" Pa (excess)\n");
    if (!floorFollows) return;
    for (std::size_t k = 0; k < reached; ++k) {
        EXPECT_NEAR(run.floor[k], run.water, 0.1 * u0) << "floor row " << k;
    }
}

TEST(Consolidation, SelfWeightColumnAgainstTheSeriesSolution) {
    checkConsolidation("consolidation", {0.005, 2e-3, 0, "CubicSpline", 2.0});
}

// The default kernel (Wendland C2, h = 1.5 dx) at the same resolution: the water flows up
// through the soil's lattice (0.4-0.6 mm here), and the paper's Eq. 23 sum of the soil at a
// water particle falls off its lattice value by 7.5e-4 per (0.1 dx)^2 of offset, a spurious rise
// of phi_l that the EOS of rho / phi_l turns into a pressure drop growing as 1 / dx^2 (-10 % of
// u0 at 5 mm with `volumeFraction: sum`, docs/validation.md). Eq. 23 normalised by the soil's
// kernel sum (the default) has no lattice error.
TEST(Consolidation, SelfWeightColumnWithTheDefaultKernel) {
    checkConsolidation("consolidationDefaultKernel", {0.005, 2e-3, 0, "WendlandC2", 1.5});
}

// The same on an Adami floor: its wall rows carry the extrapolated pore pressure, not the excess
// of the undrained start (a dynamic floor keeps it: 1280 Pa at 0.3 s in its deepest row).
TEST(Consolidation, SelfWeightColumnOnAnAdamiFloor) {
    checkConsolidation("consolidationAdamiFloor", {0.005, 2e-3, 0, "WendlandC2", 1.5, "adami"},
                       true);
}

} // namespace
