#pragma once
// Linear elastic soil skeleton (Hooke's law with the Jaumann stress rate): no yield.

#include "models/soil/SoilLaw.h"

namespace tfsph {

class LinearElasticSoil final : public SoilLaw {
public:
    explicit LinearElasticSoil(const Dictionary& dict) : SoilLaw(dict) {}
    std::string describe() const override;
};

} // namespace tfsph
