#pragma once
// An inlet (the nozzle of the seed paper's Fig. 2): its wall set is a buffer of particles that
// moves at the prescribed speed along the exit plane's normal. Before every step the buffer
// advances by the distance the speed covers since the last step; a buffer particle that passes
// the exit plane becomes a particle of the inlet's phase there (its density, mass and the
// buffer's velocity), and the buffer particle re-enters at the buffer's back, so the buffer keeps
// its count and the flux is exact: one particle per lattice row and spacing travelled. The
// buffer acts on the phases as a dynamic wall moving with that velocity (DynamicBoundary), and
// the neighbour lists watch it like a phase. The count and mass inserted are kept (and
// checkpointed), and each insertion is logged with the totals, so that the mass balance can be
// checked. A buffer particle that passes the exit beyond a mirror's plane re-enters without
// inserting one (the mirror's images stand for the phase there), so a nozzle on a symmetry plane
// is built whole and feeds its half of the scene. The speed is constant (`speed`) or a table of
// (time, speed), linear between its rows and constant beyond them (`speedTable`).

#include "boundaries/BoundaryCondition.h"
#include "core/Dictionary.h"

#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

namespace tfsph {

class Inlet final : public BoundaryCondition {
public:
    explicit Inlet(const Dictionary& dict);
    WallInteraction interaction() const override { return interaction_; }
    void configure(int dimension) override;
    bool movesWallParticles() const override { return true; }
    void start(BoundaryStep<2>& s) override { begin(s); }
    void start(BoundaryStep<3>& s) override { begin(s); }
    bool beforeStep(BoundaryStep<2>& s) override { return feed(s); }
    bool beforeStep(BoundaryStep<3>& s) override { return feed(s); }
    std::string describe() const override;
    void saveState(CheckpointWriter& out, const std::string& prefix) const override;
    void loadState(CheckpointReader& in, const std::string& prefix) override;

    /// The prescribed speed at time t [m/s], and the distance it covers from t0 to t1 [m].
    double speed(double t) const;
    double travelled(double t0, double t1) const;
    /// Particles and mass inserted since t = 0 into the inlet's phase.
    std::int64_t insertedCount() const { return insertedCount_; }
    double insertedMass() const { return insertedMass_; }

private:
    template <int D> bool feed(BoundaryStep<D>& s);
    template <int D> void begin(const BoundaryStep<D>& s);
    template <int D> static bool imaged(const BoundaryStep<D>& s, const Vec<D>& x);
    template <int D>
    void insert(const ParticleSet<D>& buffer, std::size_t k, ParticleSet<D>& phase, Index id);

    Dictionary dict_;
    WallInteraction interaction_;
    std::string phase_;
    std::vector<std::pair<double, double>> table_; ///< (time [s], speed [m/s]), times rising
    Eigen::Vector3d point_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal_ = Eigen::Vector3d::Zero(); ///< unit, the flow's direction
    int dimension_ = 3;
    double length_ = 0.0;   ///< the buffer's length along the normal [m]
    double lastTime_ = 0.0; ///< the time the buffer's positions stand for [s]
    std::int64_t insertedCount_ = 0;
    double insertedMass_ = 0.0;
};

} // namespace tfsph
