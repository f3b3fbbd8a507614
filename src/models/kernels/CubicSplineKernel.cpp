#include "models/kernels/CubicSplineKernel.h"

#include "core/Registry.h"

#include <cmath>

namespace tfsph {

double CubicSplineKernel::shape(double q) const {
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    double a = 2.0 - q;
    return 0.25 * a * a * a;
}

double CubicSplineKernel::shapeDerivative(double q) const {
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return -3.0 * q + 2.25 * q * q;
    double a = 2.0 - q;
    return -0.75 * a * a;
}

double CubicSplineKernel::normalisation(int dim) const {
    switch (dim) {
    case 1:
        return 2.0 / 3.0;
    case 2:
        return 10.0 / (7.0 * M_PI);
    default:
        return 1.0 / M_PI;
    }
}

TFSPH_REGISTER(Kernel, CubicSplineKernel, "CubicSpline", "cubic B-spline, support 2h")

} // namespace tfsph
