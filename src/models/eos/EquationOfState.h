#pragma once
// Equation of state of a weakly compressible phase: p(rho), its inverse and the sound speed.
// Evaluated per particle (never per pair), one virtual call per array.

#include <cstddef>

namespace tfsph {

class Dictionary;

class EquationOfState {
public:
    static const char* category() { return "eos"; }
    virtual ~EquationOfState() = default;
    /// Reference density rho0 [kg/m^3] and reference sound speed c0 [m/s] of the phase.
    void setReference(double rho0, double c0) {
        rho0_ = rho0;
        c0_ = c0;
        referenceChanged();
    }
    double rho0() const { return rho0_; }
    double c0() const { return c0_; }

    virtual double pressure(double rho) const = 0;
    virtual double density(double p) const = 0;
    virtual double soundSpeed(double rho) const = 0;
    /// p_i and c_i for n particles.
    virtual void evaluate(const double* rho, double* p, double* c, std::size_t n) const = 0;

protected:
    virtual void referenceChanged() {}
    double rho0_ = 1000.0, c0_ = 10.0;
};

/// Implements evaluate() with a statically dispatched loop over Derived's inline formulas.
template <class Derived> class EquationOfStateBase : public EquationOfState {
public:
    void evaluate(const double* rho, double* p, double* c, std::size_t n) const override {
        const auto& self = static_cast<const Derived&>(*this);
        for (std::size_t i = 0; i < n; ++i) {
            p[i] = self.Derived::pressure(rho[i]);
            c[i] = self.Derived::soundSpeed(rho[i]);
        }
    }
};

} // namespace tfsph
