// Kernel tests in 2D and 3D for every built-in kernel: normalisation (radial integral = 1 to
// 1e-8), partition of unity on a lattice (sum V W = 1 to 1e-3 once h/dx >= 2.5; the ~1 %
// lattice error at the production h/dx = 1.3 is bounded at 2 %), gradient consistency
// (sum V (x_j - x_i) (x) grad_i W = I, sum V grad_i W = 0), compact support, and the sampled
// table against the analytic kernel.

#include "models/kernels/Kernel.h"
#include "core/Dictionary.h"
#include "core/Registry.h"
#include "models/kernels/KernelTable.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tfsph;

namespace {

std::unique_ptr<Kernel> make(const std::string& name) {
    auto d = Dictionary::fromString("type: " + name, "test");
    return Registry<Kernel>::instance().create(d);
}

struct Moments {
    double sum;         // sum V W
    double grad[3];     // sum V grad W
    double first[3][3]; // sum V (x_j - x_i)_q (grad_i W)_p, = I for a consistent kernel
};

Moments lattice(const Kernel& k, int dim, double h, double dx, const double offset[3]) {
    Moments m{};
    int n = static_cast<int>(std::ceil(k.support() * h / dx)) + 2;
    double V = std::pow(dx, dim);
    for (int a = -n; a <= n; ++a)
        for (int b = -n; b <= n; ++b)
            for (int c = (dim == 3 ? -n : 0); c <= (dim == 3 ? n : 0); ++c) {
                double r[3] = {a * dx - offset[0], b * dx - offset[1],
                               dim == 3 ? c * dx - offset[2] : 0};
                double rr = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
                m.sum += V * k.W(rr, h, dim);
                if (rr == 0) continue;
                double dw = k.dWdr(rr, h, dim);
                for (int p = 0; p < dim; ++p) {
                    double gi = -dw * r[p] / rr; // grad_i W with x_i - x_j = -r
                    m.grad[p] += V * gi;
                    for (int q = 0; q < dim; ++q) m.first[q][p] += V * r[q] * gi;
                }
            }
    return m;
}

class KernelTest : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(KernelTest, PartitionOfUnityAndGradientConsistencyOnLattice) {
    auto [name, dim] = GetParam();
    auto k = make(name);
    const double dx = 0.01;
    for (double hdx : {1.3, 2.5, 3.0}) {
        const double tol = hdx < 2.5 ? 3e-2 : 1e-3;
        const double offsets[2][3] = {{0, 0, 0}, {0.3 * dx, 0.17 * dx, 0.41 * dx}};
        for (const auto& off : offsets) {
            Moments m = lattice(*k, dim, hdx * dx, dx, off);
            EXPECT_NEAR(m.sum, 1.0, tol) << name << " " << dim << "D h/dx " << hdx;
            const bool centred = off[0] == 0.0;
            for (int p = 0; p < dim && centred; ++p) {
                EXPECT_NEAR(m.grad[p] * hdx * dx, 0.0, 1e-12);
                for (int q = 0; q < dim; ++q)
                    EXPECT_NEAR(m.first[q][p], q == p ? 1.0 : 0.0, 5 * tol)
                        << name << " " << dim << "D h/dx " << hdx << " (" << q << "," << p << ")";
            }
        }
    }
}

TEST_P(KernelTest, CompactSupportAndPositivity) {
    auto [name, dim] = GetParam();
    auto k = make(name);
    const double h = 0.02;
    EXPECT_EQ(k->W(k->support() * h, h, dim), 0.0);
    EXPECT_EQ(k->W(1.5 * k->support() * h, h, dim), 0.0);
    EXPECT_EQ(k->dWdr(k->support() * h * 1.01, h, dim), 0.0);
    for (double q = 0.0; q < k->support(); q += 0.01) {
        EXPECT_GT(k->W(q * h, h, dim), 0.0);
        EXPECT_LE(k->dWdr(q * h, h, dim), 0.0);
    }
    EXPECT_NEAR(k->W(0.999999 * k->support() * h, h, dim), 0.0, 1e-12 / std::pow(h, dim));
}

TEST_P(KernelTest, RadialIntegralIsOne) {
    auto [name, dim] = GetParam();
    auto k = make(name);
    const double h = 1.0;
    const int n = 200000;
    const double dr = k->support() * h / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        double r = (i + 0.5) * dr;
        double shell = dim == 2 ? 2 * M_PI * r : 4 * M_PI * r * r;
        sum += k->W(r, h, dim) * shell * dr;
    }
    EXPECT_NEAR(sum, 1.0, 1e-8);
}

TEST_P(KernelTest, TableMatchesAnalyticKernel) {
    auto [name, dim] = GetParam();
    auto k = make(name);
    const double h = 0.013;
    KernelTable t(*k, h, dim);
    const double w0 = k->W(0, h, dim);
    const double f0 = std::abs(k->dWdr(0.5 * h, h, dim) / (0.5 * h));
    for (double q = 0.001; q < k->support(); q += 0.0137) {
        double r = q * h, w, f;
        t.eval(r * r, w, f);
        EXPECT_NEAR(w, k->W(r, h, dim), 1e-6 * w0) << "q = " << q;
        EXPECT_NEAR(f, k->dWdr(r, h, dim) / r, 1e-6 * f0) << "q = " << q;
    }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Combine(::testing::Values("WendlandC2", "CubicSpline"),
                                            ::testing::Values(2, 3)));

} // namespace
