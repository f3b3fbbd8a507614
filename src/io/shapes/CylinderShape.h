#pragma once
// A round cylinder or tube (3D): the lattice points (k + 1/2) dx of the scene's lattice (that
// of every box whose min lies on multiples of dx) whose distance r from the axis through `base`
// along `axis` satisfies innerRadius <= r < radius, between the end through `base` and the one
// through base + axis, and within the box `clip` {min, max} when given (the half of a round tank
// on one side of a mirror through its axis). A round nozzle's buffer, its pipe, a round tank's
// wall and the water around a pipe (innerRadius > 0).

#include "core/Dictionary.h"
#include "io/shapes/Shape.h"

namespace tfsph {

template <int D> class CylinderShape final : public Shape<D> {
public:
    explicit CylinderShape(const Dictionary& dict);
    std::vector<Vec<D>> generate(const ShapeContext& ctx) const override;

private:
    bool inClip(const Vec<D>& x) const;

    Vec<D> base_ = Vec<D>::Zero(), axis_ = Vec<D>::Zero();
    double radius_ = 0.0, innerRadius_ = 0.0;
    bool clipped_ = false;
    Vec<D> clipLo_ = Vec<D>::Zero(), clipHi_ = Vec<D>::Zero();
};

} // namespace tfsph
