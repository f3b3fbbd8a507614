#pragma once
// No dilatancy closure: phi_s stays at its initial value and psi = 0.

#include "models/dilatancy/Dilatancy.h"

namespace tfsph {

class NoDilatancy final : public Dilatancy {
public:
    explicit NoDilatancy(const Dictionary&) {}
    bool evolves() const override { return false; }
    double angle(double) const override { return 0.0; }
    double volumeFractionRate(double, double) const override { return 0.0; }
};

} // namespace tfsph
