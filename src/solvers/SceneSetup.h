#pragma once
// The parts of building a scene that every solver shares: the common schemes of sphSchemes, the
// cell grid of the domain with its periodic axes, wall particle sets with their boundary
// conditions, and the checks that every generated particle lies in the domain and no block
// overlaps a wall.

#include "boundaries/BoundaryCondition.h"
#include "core/CellList.h"
#include "core/Dictionary.h"
#include "io/shapes/Shape.h"
#include "models/integrators/Integrator.h"
#include "models/kernels/Kernel.h"

#include <memory>
#include <string>
#include <vector>

namespace tfsph {

/// What every solver reads from system/sphSchemes: the kernel, h/dx, the CFL number and the time
/// integrator, each model with the name it was selected by (for the scene report).
template <int D> struct CommonSchemes {
    std::unique_ptr<Kernel> kernel;
    std::string kernelName;
    double hdx = 0.0, cfl = 0.0;
    std::unique_ptr<Integrator<D>> integrator;
    std::string integratorName;
};

template <int D> CommonSchemes<D> readCommonSchemes(const Dictionary& schemes);

/// The periodic axes listed in constant/boundaryConditions (`periodic: [x, ...]`).
template <int D> std::array<bool, D> periodicAxes(const Dictionary& bcs);

/// The cell grid of constant/geometry's `domain` with the periodic axes of
/// constant/boundaryConditions, its cells one kernel support plus the neighbour lists' skin wide
/// (NeighbourLists<D>::cellGrid).
template <int D> Grid<D> buildGrid(const Dictionary& domain, const Dictionary& bcs, double support);

/// The free surface of particles first..last of `x` for hydrostatic and geostatic starts: half a
/// spacing above the highest one along `up` (the lattice's top row lies dx/2 below its box).
template <int D>
double blockSurface(const std::vector<Vec<D>>& x, std::size_t first, std::size_t last,
                    const Vec<D>& up, double dx);

/// An InputError naming `block` when a point of `pts` lies outside the grid's box.
template <int D>
void checkInsideDomain(const Grid<D>& grid, const Dictionary& block, const std::string& name,
                       const std::vector<Vec<D>>& pts);

template <int D> struct WallSets {
    std::vector<ParticleSet<D>> sets;
    std::vector<WallInteraction> interaction;
    std::vector<std::string> bcNames;
    std::vector<std::unique_ptr<BoundaryCondition>> conditions; ///< one per set
    /// The conditions that make images instead (mirrors), with their names and phases.
    std::vector<std::unique_ptr<BoundaryCondition>> imageConditions;
    std::vector<std::string> imageNames;
    std::vector<std::vector<bool>> imageActsOn;
};

/// Generates every entry of constant/geometry's `walls` with its boundary condition and the
/// phases it acts on; a set may not take the name of a phase. Ids continue from `nextId`. The
/// other entries of constant/boundaryConditions (besides `periodic`) are conditions that make
/// images (a mirror) and hold no wall particles.
template <int D>
WallSets<D> buildWallSets(const Dictionary& geometry, const Dictionary& bcs,
                          const ShapeContext& ctx, const Grid<D>& grid,
                          const std::vector<std::string>& phases, Index& nextId);

/// An InputError when a particle of `phase` lies closer than dx/2 to a particle of a wall set.
template <int D>
void checkOverlap(const Grid<D>& grid, const ParticleSet<D>& phase,
                  const std::vector<ParticleSet<D>>& walls, double dx);

} // namespace tfsph
