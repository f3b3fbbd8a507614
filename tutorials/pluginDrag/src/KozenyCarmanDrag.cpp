// Example plugin: the Kozeny-Carman drag law, a drag coefficient from the grain size and the
// porosity instead of a measured hydraulic conductivity. The intrinsic permeability of a bed of
// grains of diameter d at liquid fraction phi_l is kappa = d^2 phi_l^3 / (180 (1 - phi_l)^2)
// (Carman 1937), and Darcy's resistance per unit mixture volume phi_l^2 mu / kappa, so
//   C_d = 180 mu (1 - phi_l)^2 / (d^2 phi_l)      [kg/(m^3 s)], seed paper Eq. 4.
// It is compiled outside the tfsph tree against the installed package and selected in a case
// with `drag: {type: KozenyCarman, grainDiameter: ...}` once `libs: [libkozenyCarmanDrag.so]`
// loads it. The mixture calls it once per rate evaluation for all water particles.

#include <tfsph/core/Dictionary.h>
#include <tfsph/core/Plugin.h>
#include <tfsph/core/Registry.h>
#include <tfsph/models/drag/DragLaw.h>

#include <fmt/format.h>

namespace {

class KozenyCarmanDrag final : public tfsph::DragLaw {
public:
    explicit KozenyCarmanDrag(const tfsph::Dictionary& dict)
        : diameter_(dict.get<double>("grainDiameter", tfsph::allowed::positive())),
          viscosity_(dict.getOr<double>("viscosity", 1.0e-3)) {}

    void coefficients(const double* phi, const double*, double* out,
                      std::size_t n) const override {
        const double scale = 180.0 * viscosity_ / (diameter_ * diameter_);
        for (std::size_t i = 0; i < n; ++i) {
            const double solid = 1.0 - phi[i];
            out[i] = scale * solid * solid / phi[i];
        }
    }

    std::string describe() const override {
        // The hydraulic conductivity it amounts to in a bed of phi_l = 0.4, for comparison
        // with Darcy's k: k = kappa rho g / mu with water's 1000 kg/m^3 and 9.81 m/s^2.
        const double phi = 0.4;
        const double kappa = diameter_ * diameter_ * phi * phi * phi / (180.0 * 0.36);
        return fmt::format("KozenyCarman (grain diameter {} m, viscosity {} Pa s; "
                           "C_d = 180 mu phi_s^2 / (d^2 phi_l), k = {:.3g} m/s at phi_l = 0.4)",
                           diameter_, viscosity_, kappa * 1000.0 * 9.81 / viscosity_);
    }

private:
    double diameter_, viscosity_;
};

} // namespace

TFSPH_REGISTER(tfsph::DragLaw, KozenyCarmanDrag, "KozenyCarman",
               "C_d from grain size and porosity, Kozeny-Carman (example plugin)")
TFSPH_PLUGIN("kozenyCarmanDrag", "1.0", "tfsph developers",
             "Kozeny-Carman drag law from grain size and porosity, an example of an out-of-tree "
             "drag law")
