#include "io/shapes/TankShape.h"

#include "core/Registry.h"

namespace tfsph {

namespace {
const char* const kSides[] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
}

template <int D>
TankShape<D>::TankShape(const Dictionary& dict)
    : lo_(dict.getVec<D>("min")), hi_(dict.getVec<D>("max")),
      layers_(dict.get<int>("layers", allowed::atLeast(0))) {
    std::vector<std::string> sides(kSides, kSides + 2 * D);
    for (const auto& s : dict.get<std::vector<std::string>>("open")) {
        auto it = std::find(sides.begin(), sides.end(), s);
        if (it == sides.end())
            dict.fail("open",
                      fmt::format("unknown side '{}'; allowed: {}", s, fmt::join(sides, ", ")));
        open_[it - sides.begin()] = true;
    }
    for (int d = 0; d < D; ++d)
        if (!(hi_[d] > lo_[d])) dict.fail("max", "each component of max must exceed min");
}

template <int D> std::vector<Vec<D>> TankShape<D>::generate(const ShapeContext& ctx) const {
    const int layers = layers_ > 0 ? layers_ : ctx.wallLayers;
    Vec<D> lo = lo_, hi = hi_;
    for (int d = 0; d < D; ++d) {
        if (!open_[2 * d]) lo[d] -= layers * ctx.dx;
        if (!open_[2 * d + 1]) hi[d] += layers * ctx.dx;
    }
    std::vector<Vec<D>> out;
    for (const auto& x : latticeIn<D>(lo, hi, ctx.dx)) {
        bool inside = true;
        for (int d = 0; d < D; ++d) inside = inside && x[d] > lo_[d] && x[d] < hi_[d];
        if (!inside) out.push_back(x);
    }
    return out;
}

template class TankShape<2>;
template class TankShape<3>;

TFSPH_REGISTER_DIM(Shape, TankShape, "tank",
                   "layers of wall particles around a box, sides open as listed")

} // namespace tfsph
