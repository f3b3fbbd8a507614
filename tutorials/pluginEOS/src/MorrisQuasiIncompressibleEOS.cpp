// Example plugin: the quasi-incompressible equation of state of Morris, Fox & Zhu (1997,
// J. Comput. Phys. 136, Eq. 10), p = c0^2 rho, for confined flows (Poiseuille, Couette): the
// large background pressure c0^2 rho0 keeps the pressure positive and the particles ordered.
// It is compiled outside the tfsph tree against the installed package and selected in a case
// with `eos: {type: MorrisQuasiIncompressible}` once `libs: [libmorrisEOS.so]` loads it.

#include <tfsph/core/Plugin.h>
#include <tfsph/core/Registry.h>
#include <tfsph/models/eos/EquationOfState.h>

namespace {

class MorrisQuasiIncompressibleEOS final
    : public tfsph::EquationOfStateBase<MorrisQuasiIncompressibleEOS> {
public:
    explicit MorrisQuasiIncompressibleEOS(const tfsph::Dictionary& dict)
        : scale_(dict.getOr<double>("backgroundScale", 1.0)) {}
    double pressure(double rho) const override { return scale_ * c0_ * c0_ * rho; }
    double density(double p) const override { return p / (scale_ * c0_ * c0_); }
    double soundSpeed(double) const override { return c0_; }

private:
    double scale_;
};

} // namespace

TFSPH_REGISTER(tfsph::EquationOfState, MorrisQuasiIncompressibleEOS, "MorrisQuasiIncompressible",
               "p = c0^2 rho, Morris, Fox & Zhu (1997) Eq. 10 (example plugin)")
TFSPH_PLUGIN("morrisEOS", "1.0", "tfsph developers",
             "Morris (1997) quasi-incompressible EOS, an example of an out-of-tree model")
