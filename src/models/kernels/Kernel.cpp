#include "models/kernels/Kernel.h"

#include <cmath>

namespace tfsph {

double Kernel::W(double r, double h, int dim) const {
    double q = r / h;
    if (q >= support()) return 0.0;
    return normalisation(dim) / std::pow(h, dim) * shape(q);
}

double Kernel::dWdr(double r, double h, int dim) const {
    double q = r / h;
    if (q >= support()) return 0.0;
    return normalisation(dim) / std::pow(h, dim + 1) * shapeDerivative(q);
}

} // namespace tfsph
