#pragma once
// Boundary conditions of wall particle sets (constant/boundaryConditions, one entry per wall
// set named in constant/geometry). A condition says how the phases interact with its wall
// particles in the pair loops (WallInteraction), and may hook into the scene: fields it adds to
// its wall set, particles it inserts into or removes from the phases before each step (an
// inlet, an overflow), image particles it makes of the phases (a mirror), its report line and
// the state it keeps across a restart. The scene holds one condition per wall set, and one per
// entry of constant/boundaryConditions that makes images instead of holding wall particles; it
// calls each once per step or list rebuild, never per particle or pair.

#include "core/CellList.h"
#include "core/Field.h"
#include "core/ParticleSet.h"
#include "models/wallFriction/WallFriction.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tfsph {

class BoundaryCondition;
class CheckpointReader;
class CheckpointWriter;
class Dictionary;

/// How a phase interacts with a set of wall particles in the fused pair loop.
struct WallInteraction {
    bool clampDensity = true; ///< wall density never below rho0 (no suction at the wall)
    bool noSlip = true;       ///< laminar viscosity sees the wall velocity (no-slip)
    /// Per phase of the scene (by index): whether the wall set acts on it (its `phases` key,
    /// all by default; a screen holds the soil and lets the water through).
    std::vector<bool> actsOn;
    /// Acting on both phases of a mixture, the wall set stands for the mixture beyond it (its
    /// solid fraction extrapolated from the soil); an inlet's buffer is clear water instead.
    bool standsForMixture = true;
    /// The water's pressure at the wall particles is extrapolated from the water beside them
    /// (Adami et al. 2012) instead of following their own continuity equation (Crespo 2007).
    bool extrapolatePressure = false;
    WallFrictionCoefficients friction; ///< how the soil slides on the wall (wallFriction)
};

/// The keys every fixed wall condition takes (dynamic, adami, overflow): clampDensity, noSlip
/// and the soil's wallFriction.
WallInteraction readWallInteraction(const Dictionary& dict);

/// What a condition may change before a step.
template <int D> struct BoundaryStep {
    std::vector<std::string> phaseNames;
    std::vector<ParticleSet<D>*> phases; ///< the scene's phases, by index
    const std::vector<bool>& actsOn;     ///< the phases the condition's wall set acts on
    const std::string& name;             ///< the condition's entry in constant/boundaryConditions
    ParticleSet<D>* wall;                ///< its own wall set (null for a mirror)
    const Grid<D>& grid;
    double time;   ///< the clock at the start of the step [s]
    double dx;     ///< the particle spacing [m]
    Index& nextId; ///< the next free particle id, for inserted particles
    /// The conditions that make images (mirrors): where one's imagedAt holds, its images stand
    /// for the particles, so a condition inserts none there.
    const std::vector<const BoundaryCondition*>& imaging;
};

/// Image particles of a phase: parent particle parents[k] has its image at R x + b, where every
/// vector field of the parent is mapped by R and every tensor field T by R T R^T.
template <int D> struct ImageMap {
    Eigen::Matrix<double, D, D> R = Eigen::Matrix<double, D, D>::Identity();
    Vec<D> b = Vec<D>::Zero();
    std::vector<std::size_t> parents;
};

class BoundaryCondition {
public:
    static const char* category() { return "boundaryCondition"; }
    virtual ~BoundaryCondition() = default;
    virtual WallInteraction interaction() const = 0;
    /// Called once with the scene's dimension, before any other hook: reads the keys whose
    /// size depends on it (points, normals).
    virtual void configure(int /*dimension*/) {}
    /// Fields the condition adds to its wall set, besides those the materials declare.
    virtual std::vector<FieldSpec> wallFields() const { return {}; }
    /// Once, when the scene is built (at t = 0, before any output): checks the condition's keys
    /// against the phases and its wall set, and takes what it needs of them.
    virtual void start(BoundaryStep<2>&) {}
    virtual void start(BoundaryStep<3>&) {}
    /// Before every step: particles inserted into or removed from the phases (ParticleSet
    /// append, remove). True when a set changed size (the scene then rebuilds its lists). An
    /// inserted particle needs every field of its set set by the condition (the integrator's
    /// copies such as velocityPrevious included): copy them from the particle it stands for.
    virtual bool beforeStep(BoundaryStep<2>&) { return false; }
    virtual bool beforeStep(BoundaryStep<3>&) { return false; }
    /// Whether the condition moves its wall particles in beforeStep (an inlet's buffer): the
    /// neighbour lists then watch them like the phases'.
    virtual bool movesWallParticles() const { return false; }
    /// Whether the condition stands for image particles of the phases rather than wall
    /// particles of its own (it then has no entry in constant/geometry).
    virtual bool makesImages() const { return false; }
    /// The parents of the images that phase set `phase` needs for sums of support `radius`
    /// (every particle whose image may come within `radius` of a particle), and their map.
    virtual void images(const ParticleSet<2>&, double /*radius*/, ImageMap<2>&) const {}
    virtual void images(const ParticleSet<3>&, double /*radius*/, ImageMap<3>&) const {}
    /// Whether the images stand for the particles at x (beyond a mirror's plane; the components
    /// past the scene's dimension are 0).
    virtual bool imagedAt(const Eigen::Vector3d& /*x*/) const { return false; }
    /// A line of the scene report beyond the condition's type ("" for none).
    virtual std::string describe() const { return ""; }
    /// State outside the particle fields that outlives a step, as records under `prefix`.
    virtual void saveState(CheckpointWriter&, const std::string&) const {}
    virtual void loadState(CheckpointReader&, const std::string&) {}
};

} // namespace tfsph
