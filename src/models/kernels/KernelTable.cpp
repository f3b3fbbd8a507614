#include "models/kernels/KernelTable.h"

#include <cmath>

namespace tfsph {

KernelTable::KernelTable(const Kernel& kernel, double h, int dim, int samples)
    : h_(h), radius_(kernel.support() * h), radius2_(radius_ * radius_), samples_(samples) {
    const double qMax = kernel.support();
    scale_ = samples / (qMax * h);
    table_.assign(2 * (samples + 2), 0.0);
    double norm = kernel.normalisation(dim) / std::pow(h, dim);
    for (int k = 0; k <= samples; ++k) {
        double q = qMax * k / samples;
        // F = f'(q) / (q h^2): take the q -> 0 limit from a tiny q (f' is odd about 0).
        double qf = std::max(q, 1e-6 * qMax);
        table_[2 * k] = norm * kernel.shape(q);
        table_[2 * k + 1] = norm * kernel.shapeDerivative(qf) / (qf * h * h);
    }
    wFloat_.resize(samples + 2);
    fFloat_.resize(samples + 2);
    for (int k = 0; k < samples + 2; ++k) {
        wFloat_[k] = static_cast<float>(table_[2 * k]);
        fFloat_[k] = static_cast<float>(table_[2 * k + 1]);
    }
}

} // namespace tfsph
