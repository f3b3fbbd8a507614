#include "io/shapes/BoxShape.h"

#include "core/Registry.h"

namespace tfsph {

template <int D>
BoxShape<D>::BoxShape(const Dictionary& dict)
    : lo_(dict.getVec<D>("min")), hi_(dict.getVec<D>("max")) {
    for (int d = 0; d < D; ++d)
        if (!(hi_[d] > lo_[d])) dict.fail("max", "each component of max must exceed min");
}

template <int D> std::vector<Vec<D>> BoxShape<D>::generate(const ShapeContext& ctx) const {
    return latticeIn<D>(lo_, hi_, ctx.dx);
}

template class BoxShape<2>;
template class BoxShape<3>;

TFSPH_REGISTER_DIM(Shape, BoxShape, "box", "axis-aligned box filled with a lattice")

} // namespace tfsph
