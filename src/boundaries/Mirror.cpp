#include "boundaries/Mirror.h"

#include "boundaries/ImageCopy.h"
#include "boundaries/PlaneEntry.h"
#include "core/Log.h"
#include "core/Registry.h"

#include <fmt/ranges.h>

namespace tfsph {

Mirror::Mirror(const Dictionary& dict) : dict_(dict) {}

void Mirror::configure(int dimension) {
    dimension_ = dimension;
    const PlaneEntry plane =
        readPlane(dict_, dimension, "a mirror plane",
                  "it points from the plane into the particles' side, e.g. [1, 0] for a plane "
                  "x = x0 with the particles at x > x0");
    point_ = plane.point;
    normal_ = plane.normal;
}

/// x -> x - 2 ((x - p).n) n: R = I - 2 n n^T, b = 2 (p.n) n.
template <int D> ImageMap<D> Mirror::map() const {
    ImageMap<D> m;
    const Vec<D> n = normal_.head<D>();
    m.R = Eigen::Matrix<double, D, D>::Identity() - 2.0 * n * n.transpose();
    m.b = 2.0 * point_.head<D>().dot(n) * n;
    return m;
}

template <int D>
void Mirror::parents(const ParticleSet<D>& phase, double radius, ImageMap<D>& out) const {
    // An image lies at least d_i + d_j from a particle of the phase, d the distances to the
    // plane, so parents within `radius` serve the phase; a wall particle beyond the plane (by
    // at most `radius`: farther ones touch no particle) meets images of parents within twice.
    out = map<D>();
    const Vec<D> n = normal_.head<D>(), p = point_.head<D>();
    const auto& x = phase.position();
    for (std::size_t i = 0; i < x.size(); ++i)
        if ((x[i] - p).dot(n) < 2.0 * radius) out.parents.push_back(i);
}

template <int D> bool Mirror::reflectCrossed(BoundaryStep<D>& s) const {
    const ImageMap<D> m = map<D>();
    const Vec<D> n = normal_.head<D>(), p = point_.head<D>();
    for (std::size_t k = 0; k < s.phases.size(); ++k) {
        if (!s.actsOn[k]) continue;
        ParticleSet<D>& set = *s.phases[k];
        const ImageCopy<D> reflect(set, set, m);
        const auto& x = set.position();
        for (std::size_t i = 0; i < x.size(); ++i)
            if ((x[i] - p).dot(n) < 0) reflect.copy(i, i);
    }
    return false;
}

std::string Mirror::describe() const {
    return fmt::format("images of the particles across the plane through ({:.6g}) with normal "
                       "({:.4g})",
                       fmt::join(point_.data(), point_.data() + dimension_, ", "),
                       fmt::join(normal_.data(), normal_.data() + dimension_, ", "));
}

TFSPH_REGISTER(BoundaryCondition, Mirror, "mirror",
               "a symmetry plane: image particles of the phases made at run time")

} // namespace tfsph
