#pragma once
// Linear (isothermal acoustic) equation of state: p = c0^2 (rho - rho0), c = c0.

#include "models/eos/EquationOfState.h"

namespace tfsph {

class LinearEOS final : public EquationOfStateBase<LinearEOS> {
public:
    explicit LinearEOS(const Dictionary&) {}
    double pressure(double rho) const override { return c0_ * c0_ * (rho - rho0_); }
    double density(double p) const override { return rho0_ + p / (c0_ * c0_); }
    double soundSpeed(double) const override { return c0_; }
};

} // namespace tfsph
