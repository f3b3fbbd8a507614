#pragma once
// Critical-state dilatancy of Pailha & Pouliquen (2009), seed paper Eqs. 7-8:
// (1/phi_s) d phi_s/dt = -tan(psi) |gamma dot|, tan(psi) = K3 (phi_s - phi_eq).
// Dense packings (phi_s > phi_eq) dilate with psi > 0, loose ones compact with psi < 0, both
// towards phi_eq.

#include "models/dilatancy/Dilatancy.h"

namespace tfsph {

class PailhaPouliquenDilatancy final : public Dilatancy {
public:
    /// Reads K3 [-] and phiEq [-], the volume fraction of the steady (critical) state.
    explicit PailhaPouliquenDilatancy(const Dictionary& dict);
    bool evolves() const override { return true; }
    double angle(double phi) const override;
    double volumeFractionRate(double phi, double shearRate) const override;

private:
    double K3_, phiEq_;
};

} // namespace tfsph
