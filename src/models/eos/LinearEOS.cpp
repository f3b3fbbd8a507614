#include "models/eos/LinearEOS.h"

#include "core/Registry.h"

namespace tfsph {

TFSPH_REGISTER(EquationOfState, LinearEOS, "linear", "linear EOS p = c0^2 (rho - rho0)")

} // namespace tfsph
