#include "models/eos/TaitEOS.h"

#include "core/Registry.h"

namespace tfsph {

TaitEOS::TaitEOS(const Dictionary& dict)
    : gamma_(dict.get<double>("gamma", allowed::range(1.0, 20.0, false, false))) {
    referenceChanged();
}

TFSPH_REGISTER(EquationOfState, TaitEOS, "Tait", "Tait/Cole stiffened EOS, seed paper Eq. 9")

} // namespace tfsph
