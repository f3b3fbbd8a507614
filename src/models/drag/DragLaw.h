#pragma once
// Interphase drag laws: the coefficient C_d of the resistance C_d (v_l - v_s) that water and
// soil exert on each other (seed paper Eq. 4), a force per unit mixture volume [N/m^3] per unit
// relative speed, so C_d is in kg/(m^3 s). The mixture evaluates C_d once per water particle
// and rate evaluation, one call per array; the pair loop only reads the result.

#include <cstddef>
#include <string>

namespace tfsph {

class Dictionary;

class DragLaw {
public:
    static const char* category() { return "drag"; }
    virtual ~DragLaw() = default;
    /// C_d [kg/(m^3 s)] of n water particles from their liquid volume fraction phi_l [-] and
    /// intrinsic density rho~_l [kg/m^3] (the water's density over phi_l).
    virtual void coefficients(const double* liquidFraction, const double* intrinsicDensity,
                              double* out, std::size_t n) const = 0;
    /// One line for the scene report: the law and its parameters.
    virtual std::string describe() const = 0;
};

} // namespace tfsph
