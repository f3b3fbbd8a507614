#pragma once
// Walls of a rectangular tank: `layers` lattice layers outside the inner box [min, max] on
// every side except those listed in `open` (xMin, xMax, yMin, yMax, zMin, zMax).

#include "core/Dictionary.h"
#include "io/shapes/Shape.h"

#include <array>

namespace tfsph {

template <int D> class TankShape final : public Shape<D> {
public:
    explicit TankShape(const Dictionary& dict);
    std::vector<Vec<D>> generate(const ShapeContext& ctx) const override;

private:
    Vec<D> lo_, hi_;
    std::array<bool, 2 * D> open_{};
    int layers_;
};

} // namespace tfsph
