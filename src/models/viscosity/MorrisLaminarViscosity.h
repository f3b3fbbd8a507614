#pragma once
// Laminar viscosity of Morris, Fox & Zhu (1997) with kinematic viscosity nu [m^2/s].

#include "models/viscosity/LaminarViscosity.h"

namespace tfsph {

class MorrisLaminarViscosity final : public LaminarViscosity {
public:
    explicit MorrisLaminarViscosity(const Dictionary& dict);
    double nu() const override { return nu_; }

private:
    double nu_;
};

} // namespace tfsph
