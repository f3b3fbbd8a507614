#pragma once
// A particle-block shape: fills a region with a lattice of spacing dx (constant/geometry).

#include "core/Types.h"

#include <vector>

namespace tfsph {

class Dictionary;

struct ShapeContext {
    double dx;      ///< particle spacing [m]
    int wallLayers; ///< layers a wall needs to cover the kernel support
};

template <int D> class Shape {
public:
    static const char* category() { return "shape"; }
    virtual ~Shape() = default;
    virtual std::vector<Vec<D>> generate(const ShapeContext& ctx) const = 0;
};

/// Lattice points lo + (k + 1/2) dx inside [lo, hi] (every cell centre of a dx grid).
template <int D> std::vector<Vec<D>> latticeIn(const Vec<D>& lo, const Vec<D>& hi, double dx);

} // namespace tfsph
