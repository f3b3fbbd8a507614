#pragma once
// A mirror (symmetry plane): the phases it acts on see, across the plane, the images of their
// own particles near it, made at run time (seed paper Fig. 1: the half tank of the impinging
// jet). An image carries every field of its parent, vectors reflected and tensors (the soil's
// stress) mirrored as R T R^T, so the pair sums near the plane are those of the whole, symmetric
// scene and the plane transmits no shear and no flow. A particle that crosses the plane is
// reflected back. The condition holds no wall particles: it is an entry of
// constant/boundaryConditions without one in constant/geometry. Wall sets that meet the plane
// are not imaged: they must continue beyond it by the kernel support, as a whole nozzle's buffer
// does (an inlet inserts no particles beyond the plane).

#include "boundaries/BoundaryCondition.h"
#include "core/Dictionary.h"

#include <Eigen/Core>

namespace tfsph {

class Mirror final : public BoundaryCondition {
public:
    explicit Mirror(const Dictionary& dict);
    WallInteraction interaction() const override { return {}; }
    void configure(int dimension) override;
    bool makesImages() const override { return true; }
    void images(const ParticleSet<2>& phase, double radius, ImageMap<2>& out) const override {
        parents(phase, radius, out);
    }
    void images(const ParticleSet<3>& phase, double radius, ImageMap<3>& out) const override {
        parents(phase, radius, out);
    }
    bool imagedAt(const Eigen::Vector3d& x) const override { return (x - point_).dot(normal_) < 0; }
    bool beforeStep(BoundaryStep<2>& s) override { return reflectCrossed(s); }
    bool beforeStep(BoundaryStep<3>& s) override { return reflectCrossed(s); }
    std::string describe() const override;

private:
    template <int D> ImageMap<D> map() const;
    template <int D>
    void parents(const ParticleSet<D>& phase, double radius, ImageMap<D>& out) const;
    template <int D> bool reflectCrossed(BoundaryStep<D>& s) const;

    Dictionary dict_;
    Eigen::Vector3d point_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal_ = Eigen::Vector3d::Zero(); ///< unit, into the phases' side
    int dimension_ = 3;
};

} // namespace tfsph
