#include "models/soil/LinearElasticSoil.h"

#include "core/Registry.h"

namespace tfsph {

std::string LinearElasticSoil::describe() const {
    return "linearElastic (" + SoilLaw::describe() + ")";
}

TFSPH_REGISTER(SoilLaw, LinearElasticSoil, "linearElastic",
               "linear elastic skeleton, Hooke's law with the Jaumann stress rate")

} // namespace tfsph
