#pragma once
// Tait (Cole) equation of state, seed paper Eq. (9): p = B [(rho/rho0)^gamma - 1],
// B = rho0 c0^2 / gamma (Monaghan 1994); gamma is the paper's lambda (7 for water).

#include "models/eos/EquationOfState.h"

#include <cmath>

namespace tfsph {

class TaitEOS final : public EquationOfStateBase<TaitEOS> {
public:
    explicit TaitEOS(const Dictionary& dict);
    double gamma() const { return gamma_; }
    double pressure(double rho) const override { return B_ * (power(rho / rho0_, gamma_) - 1.0); }
    double density(double p) const override { return rho0_ * std::pow(1.0 + p / B_, 1.0 / gamma_); }
    double soundSpeed(double rho) const override {
        return c0_ * power(rho / rho0_, 0.5 * (gamma_ - 1.0));
    }

private:
    /// x^e, by multiplications when e is a small whole number (gamma = 7: x^7 and x^3), which
    /// is several times cheaper than std::pow in the per-particle EOS loop.
    static double power(double x, double e) {
        if (e == std::floor(e) && e >= 0 && e <= 16) {
            double r = 1.0, b = x;
            for (auto n = static_cast<unsigned>(e); n; n >>= 1, b *= b)
                if (n & 1u) r *= b;
            return r;
        }
        return std::pow(x, e);
    }
    void referenceChanged() override { B_ = rho0_ * c0_ * c0_ / gamma_; }
    double gamma_;
    double B_ = 0.0;
};

} // namespace tfsph
