#pragma once
// Dilatancy closures: the dilatancy angle psi that a solid volume fraction phi_s implies (seed
// paper Eq. 8). The angle enters the Drucker-Prager coefficients through the apparent friction
// angle theta + psi (Eqs. 12-13) and the non-associated plastic potential, whose volumetric part
// makes the skeleton dilate at Eq. 7's rate tan(psi) |gamma dot|
// (DruckerPragerNonAssociated.h). phi_s itself is the skeleton's own, rho / rho~_s from its
// continuity equation (ElastoPlastic.h): Eq. 7 is what the plastic flow does to it, not a second
// field integrated beside it.

namespace tfsph {

class Dictionary;

class Dilatancy {
public:
    static const char* category() { return "dilatancy"; }
    virtual ~Dilatancy() = default;
    /// Whether the closure sets psi (phi_s is then a field of the soil).
    virtual bool active() const = 0;
    /// The dilatancy angle psi [rad] at volume fraction `phi`, shear rate `shearRate` [1/s]
    /// (sqrt(2 gamma_ij gamma_ij) of the deviatoric strain rate: the rate of simple shear) and
    /// effective mean pressure `pressure` [Pa]; a closure without a fluid viscosity reads phi
    /// alone.
    virtual double angle(double phi, double shearRate, double pressure) const = 0;
    /// eta_f [Pa s] of the viscous number J = eta_f shearRate / pressure that the steady state
    /// phi_eq(J) reads; 0: phi_eq does not depend on the rate.
    virtual double fluidViscosity() const { return 0.0; }
    /// The length [m] over which psi reads phi_s (solvers/materials/NonlocalSolidFraction.h);
    /// 0: the particle's own phi_s.
    virtual double nonlocalLength() const { return 0.0; }
    /// m of the over-non-local phi_s that psi reads, m phi_avg + (1 - m) phi_s
    /// (NonlocalSolidFraction.h); 1: the average itself.
    virtual double nonlocalWeight() const { return 1.0; }
};

} // namespace tfsph
