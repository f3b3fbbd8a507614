#pragma once
// An overflow (outlet) wall: dynamic wall particles (DynamicBoundary) that also remove, before
// every step, the particles of the phases they act on that lie beyond any of their planes:
// above the water level of a tank kept at a constant depth (the impinging-jet tank of the seed
// paper, Fig. 10), or past an outlet. The count and mass removed are kept (and checkpointed), and
// each removal is logged with the totals, so that the water's mass balance can be checked.

#include "boundaries/BoundaryCondition.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace tfsph {

class Overflow final : public BoundaryCondition {
public:
    explicit Overflow(const Dictionary& dict);
    WallInteraction interaction() const override { return interaction_; }
    void configure(int dimension) override;
    bool beforeStep(BoundaryStep<2>& s) override { return remove(s); }
    bool beforeStep(BoundaryStep<3>& s) override { return remove(s); }
    std::string describe() const override;
    void saveState(CheckpointWriter& out, const std::string& prefix) const override;
    void loadState(CheckpointReader& in, const std::string& prefix) override;

    /// Particles and mass removed since t = 0, per phase of the scene (by index).
    const std::vector<std::int64_t>& removedCount() const { return removedCount_; }
    const std::vector<double>& removedMass() const { return removedMass_; }

private:
    /// A half space x . normal > offset (normal of unit length, pointing out of the water).
    struct Plane {
        Eigen::Vector3d normal;
        double offset;
    };
    template <int D> bool remove(BoundaryStep<D>& s);
    template <int D> bool beyond(const Vec<D>& x) const;

    std::vector<Dictionary> planeEntries_;
    std::vector<Plane> planes_;
    int dimension_ = 3;
    WallInteraction interaction_;
    std::vector<std::int64_t> removedCount_;
    std::vector<double> removedMass_;
};

} // namespace tfsph
