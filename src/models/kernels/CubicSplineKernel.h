#pragma once
// Cubic B-spline kernel, support 2h (Monaghan & Lattanzio 1985):
// f(q) = 1 - 1.5 q^2 + 0.75 q^3 (q < 1), 0.25 (2 - q)^3 (1 <= q < 2);
// sigma_1D = 2/3, sigma_2D = 10/(7 pi), sigma_3D = 1/pi.

#include "models/kernels/Kernel.h"

namespace tfsph {

class CubicSplineKernel final : public Kernel {
public:
    explicit CubicSplineKernel(const Dictionary&) {}
    double support() const override { return 2.0; }
    double shape(double q) const override;
    double shapeDerivative(double q) const override;
    double normalisation(int dim) const override;
};

} // namespace tfsph
