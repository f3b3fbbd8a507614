#pragma once
// An axis-aligned box [min, max] filled with a lattice of spacing dx.

#include "core/Dictionary.h"
#include "io/shapes/Shape.h"

namespace tfsph {

template <int D> class BoxShape final : public Shape<D> {
public:
    explicit BoxShape(const Dictionary& dict);
    std::vector<Vec<D>> generate(const ShapeContext& ctx) const override;

private:
    Vec<D> lo_, hi_;
};

} // namespace tfsph
