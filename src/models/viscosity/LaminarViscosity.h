#pragma once
// Physical (laminar) viscosity of a fluid phase: kinematic viscosity nu [m^2/s] used in the
// Morris et al. (1997) form
//   a_i += sum_j m_j nu (rho_i + rho_j) / (rho_i rho_j) (x_ij . grad_i W_ij) / r_ij^2 v_ij

namespace tfsph {

class Dictionary;

class LaminarViscosity {
public:
    static const char* category() { return "viscosity"; }
    virtual ~LaminarViscosity() = default;
    /// Kinematic viscosity [m^2/s]; 0 for an inviscid phase.
    virtual double nu() const = 0;
};

} // namespace tfsph
