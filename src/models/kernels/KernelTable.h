#pragma once
// The chosen kernel sampled once per run on a fine uniform grid in q = r/h, so that the pair
// loops evaluate any kernel (built-in or plugin) with no virtual call per pair; linear
// interpolation between 16384 samples is accurate to about 1e-8 of the peak values.

#include <cmath>

#include "models/kernels/Kernel.h"

#include <vector>

namespace tfsph {

class KernelTable {
public:
    KernelTable() = default;
    KernelTable(const Kernel& kernel, double h, int dim, int samples = 16384);

    double supportRadius() const { return radius_; }
    double radius2() const { return radius2_; }
    double h() const { return h_; }

    /// W and F = (dW/dr)/r at squared distance r2 < radius2(); gradW_i = (x_i - x_j) F.
    void eval(double r2, double& w, double& f) const {
        double u = std::sqrt(r2) * scale_;
        auto k = static_cast<std::size_t>(u);
        double t = u - static_cast<double>(k);
        const double* e = &table_[2 * k];
        w = e[0] + t * (e[2] - e[0]);
        f = e[1] + t * (e[3] - e[1]);
    }

    /// Single-precision samples for the pair loops (half the cache of the double table):
    /// u = r scale, k = min(floor(u), last), value = s[k] + (u - k)(s[k+1] - s[k]).
    struct FloatSamples {
        const float *w, *f;
        float scale;
        int last;
    };
    FloatSamples floatSamples() const {
        return {wFloat_.data(), fFloat_.data(), static_cast<float>(scale_), samples_};
    }

private:
    std::vector<double> table_;          ///< interleaved (W, F) at q_k, k = 0..samples+1
    std::vector<float> wFloat_, fFloat_; ///< W and F at q_k, k = 0..samples+1
    double h_ = 0, radius_ = 0, radius2_ = 0, scale_ = 0;
    int samples_ = 0;
};

} // namespace tfsph
