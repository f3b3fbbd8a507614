#pragma once
// Dilatancy closures: how the solid volume fraction phi_s evolves under shear and which
// dilatancy angle psi it implies (seed paper Eqs. 7-8). The angle enters the Drucker-Prager
// coefficients through the apparent friction angle theta + psi (Eqs. 12-13) and the
// non-associated plastic potential (Eqs. 16-17).

namespace tfsph {

class Dictionary;

class Dilatancy {
public:
    static const char* category() { return "dilatancy"; }
    virtual ~Dilatancy() = default;
    /// Whether phi_s evolves (the solver integrates it only then).
    virtual bool evolves() const = 0;
    /// The dilatancy angle psi [rad] at volume fraction `phi`.
    virtual double angle(double phi) const = 0;
    /// d phi_s / dt at volume fraction `phi` and shear rate magnitude |gamma dot| [1/s].
    virtual double volumeFractionRate(double phi, double shearRate) const = 0;
};

} // namespace tfsph
