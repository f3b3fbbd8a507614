#pragma once
// No particle shifting: the particles move with their velocity alone (the default).

#include "models/shifting/Shifting.h"

namespace tfsph {

class NoShifting final : public Shifting {
public:
    explicit NoShifting(const Dictionary&) {}
    bool active() const override { return false; }
    void displacements(const ShiftingSums*, const double*, std::size_t, const ShiftingContext&,
                       double*) const override {}
    std::string describe() const override { return "none"; }
};

} // namespace tfsph
