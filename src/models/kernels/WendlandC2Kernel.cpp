#include "models/kernels/WendlandC2Kernel.h"

#include "core/Registry.h"

#include <cmath>

namespace tfsph {

double WendlandC2Kernel::shape(double q) const {
    if (q >= 2.0) return 0.0;
    double a = 1.0 - 0.5 * q;
    return a * a * a * a * (2.0 * q + 1.0);
}

double WendlandC2Kernel::shapeDerivative(double q) const {
    if (q >= 2.0) return 0.0;
    double a = 1.0 - 0.5 * q;
    return -5.0 * q * a * a * a;
}

double WendlandC2Kernel::normalisation(int dim) const {
    switch (dim) {
    case 1:
        return 3.0 / 4.0;
    case 2:
        return 7.0 / (4.0 * M_PI);
    default:
        return 21.0 / (16.0 * M_PI);
    }
}

TFSPH_REGISTER(Kernel, WendlandC2Kernel, "WendlandC2", "Wendland C2 (quintic), support 2h")

} // namespace tfsph
