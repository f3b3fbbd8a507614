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
    double pressure(double rho) const override {
        return B_ * (std::pow(rho / rho0_, gamma_) - 1.0);
    }
    double density(double p) const override { return rho0_ * std::pow(1.0 + p / B_, 1.0 / gamma_); }
    double soundSpeed(double rho) const override {
        return c0_ * std::pow(rho / rho0_, 0.5 * (gamma_ - 1.0));
    }

private:
    void referenceChanged() override { B_ = rho0_ * c0_ * c0_ / gamma_; }
    double gamma_;
    double B_ = 0.0;
};

} // namespace tfsph
