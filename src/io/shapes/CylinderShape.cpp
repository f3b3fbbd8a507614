#include "io/shapes/CylinderShape.h"

#include "core/Registry.h"

#include <cmath>

namespace tfsph {

template <int D> CylinderShape<D>::CylinderShape(const Dictionary& dict) {
    if (D != 3)
        dict.fail("shape", "a cylinder is a 3D shape; in 2D its section is a box (shape: box)");
    base_ = dict.getVec<D>("base");
    axis_ = dict.getVec<D>("axis");
    radius_ = dict.get<double>("radius", allowed::positive());
    innerRadius_ = dict.get<double>("innerRadius", allowed::nonNegative());
    if (!(axis_.norm() > 0))
        dict.fail("axis", "the axis (from the centre of one end to the other's) must not be zero");
    if (!(innerRadius_ < radius_))
        dict.fail("innerRadius", fmt::format("must be less than radius ({:.6g} m)", radius_));
    if (!dict.has("clip")) return;
    const Dictionary clip = dict.sub("clip");
    clipped_ = true;
    clipLo_ = clip.getVec<D>("min");
    clipHi_ = clip.getVec<D>("max");
    for (int d = 0; d < D; ++d)
        if (!(clipHi_[d] > clipLo_[d])) clip.fail("max", "each component of max must exceed min");
}

template <int D> std::vector<Vec<D>> CylinderShape<D>::generate(const ShapeContext& ctx) const {
    const double length = axis_.norm();
    const Vec<D> a = axis_ / length;
    Vec<D> lo, hi;
    for (int d = 0; d < D; ++d) {
        // The bounding box, widened to the lattice's cells so that the lattice is the scene's.
        const double reach = radius_ * std::sqrt(std::max(0.0, 1.0 - a[d] * a[d]));
        const double l = std::min(base_[d], base_[d] + axis_[d]) - reach;
        const double h = std::max(base_[d], base_[d] + axis_[d]) + reach;
        lo[d] = std::floor(l / ctx.dx) * ctx.dx;
        hi[d] = std::ceil(h / ctx.dx) * ctx.dx;
    }
    std::vector<Vec<D>> out;
    for (const auto& x : latticeIn<D>(lo, hi, ctx.dx)) {
        const double s = (x - base_).dot(a);
        const double r = (x - base_ - s * a).norm();
        if (s > 0 && s < length && r >= innerRadius_ && r < radius_ && inClip(x)) out.push_back(x);
    }
    return out;
}

template <int D> bool CylinderShape<D>::inClip(const Vec<D>& x) const {
    if (!clipped_) return true;
    for (int d = 0; d < D; ++d)
        if (x[d] < clipLo_[d] || x[d] > clipHi_[d]) return false;
    return true;
}

template class CylinderShape<2>;
template class CylinderShape<3>;

TFSPH_REGISTER_DIM(Shape, CylinderShape, "cylinder",
                   "round cylinder or tube (3D): innerRadius <= r < radius about an axis")

} // namespace tfsph
