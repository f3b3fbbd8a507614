#pragma once
// An inviscid phase: the fused pair loop is instantiated without the laminar term.

#include "models/viscosity/LaminarViscosity.h"

namespace tfsph {

class NoLaminarViscosity final : public LaminarViscosity {
public:
    explicit NoLaminarViscosity(const Dictionary&) {}
    double nu() const override { return 0.0; }
};

} // namespace tfsph
