#pragma once
// Critical-state dilatancy of Pailha & Pouliquen (2009), seed paper Eq. 8:
// tan(psi) = K3 (phi_s - phi_eq). Dense packings (phi_s > phi_eq) dilate with psi > 0, loose
// ones compact with psi < 0, both towards phi_eq at Eq. 7's rate,
// (1/phi_s) d phi_s/dt = -tan(psi) |gamma dot|, which the non-associated plastic potential
// carries out (DruckerPragerNonAssociated.h).
// With a fluid viscosity eta_f the steady state is that of a sheared suspension,
// phi_eq(J) = phi_eq / (1 + sqrt(J)) at the viscous number J = eta_f gamma dot / p' (Boyer,
// Guazzelli & Pouliquen 2011, the form Pailha & Pouliquen 2009 write): a skeleton sheared with
// little effective pressure left, a liquefied one, dilates back towards a pressure of order
// eta_f gamma dot / J, where the rate-independent closure would keep it compacting at p' = 0.
// tan(psi) is then bounded above by 1 (45 deg, the limit the initial packing is held to).

#include "models/dilatancy/Dilatancy.h"

namespace tfsph {

class PailhaPouliquenDilatancy final : public Dilatancy {
public:
    /// Reads K3 [-], phiEq [-], the volume fraction of the steady (critical) state, and
    /// nonlocalLength [m], the length over which psi reads phi_s (0: the particle's own), and
    /// nonlocalWeight [-], m >= 1 of the over-non-local phi_s m phi_avg + (1 - m) phi_s, and
    /// fluidViscosity [Pa s], eta_f of the viscous number (0: phi_eq is rate-independent).
    explicit PailhaPouliquenDilatancy(const Dictionary& dict);
    bool active() const override { return true; }
    double angle(double phi, double shearRate, double pressure) const override;
    double fluidViscosity() const override { return fluidViscosity_; }
    double nonlocalLength() const override { return nonlocalLength_; }
    double nonlocalWeight() const override { return nonlocalWeight_; }

private:
    double K3_, phiEq_, nonlocalLength_, nonlocalWeight_, fluidViscosity_;
};

} // namespace tfsph
