#pragma once
// Smoothing kernel W(r, h) = sigma_D / h^D * f(q), q = r / h, with compact support q < qMax.

#include <string>

namespace tfsph {

class Dictionary;

class Kernel {
public:
    static const char* category() { return "kernel"; }
    virtual ~Kernel() = default;
    /// Support radius in units of h.
    virtual double support() const = 0;
    /// Unnormalised shape f(q) and its derivative df/dq.
    virtual double shape(double q) const = 0;
    virtual double shapeDerivative(double q) const = 0;
    /// sigma_D such that the integral of W over R^D is 1.
    virtual double normalisation(int dim) const = 0;

    double W(double r, double h, int dim) const;
    /// dW/dr.
    double dWdr(double r, double h, int dim) const;
};

} // namespace tfsph
