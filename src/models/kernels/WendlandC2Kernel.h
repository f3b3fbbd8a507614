#pragma once
// Wendland C2 ("quintic") kernel, support 2h (Wendland 1995), the seed paper's choice:
// f(q) = (1 - q/2)^4 (2q + 1), sigma_2D = 7/(4 pi), sigma_3D = 21/(16 pi).

#include "models/kernels/Kernel.h"

namespace tfsph {

class WendlandC2Kernel final : public Kernel {
public:
    explicit WendlandC2Kernel(const Dictionary&) {}
    double support() const override { return 2.0; }
    double shape(double q) const override;
    double shapeDerivative(double q) const override;
    double normalisation(int dim) const override;
};

} // namespace tfsph
