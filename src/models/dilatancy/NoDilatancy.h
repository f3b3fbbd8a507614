#pragma once
// No dilatancy closure: psi = 0.

#include "models/dilatancy/Dilatancy.h"

namespace tfsph {

class NoDilatancy final : public Dilatancy {
public:
    explicit NoDilatancy(const Dictionary&) {}
    bool active() const override { return false; }
    double angle(double, double, double) const override { return 0.0; }
};

} // namespace tfsph
