#pragma once
// The neighbour lists of a scene: one Verlet list with a skin (NeighbourList.h) for every ordered
// pair (destination set, source set) of its particle sets that a pair loop sums over, with one
// skin and one rebuild rule. Sets are moving (the phases: sorted by cell at every rebuild, and
// watched for displacement), fixed (wall sets: sorted by cell once, when attached; a wall set
// that its condition moves, an inlet's buffer, is watched and sorted again at every rebuild like
// a phase) or images (the image particles of a mirror: remade from the moving sets at every
// rebuild, after these are sorted, then sorted themselves; between rebuilds they follow their
// parents, so the parents' displacement stands for theirs). It keeps the lists (moving a, any set
// b) and (fixed w, moving or image set b); fixed sets do not interact with each other, and no list
// has an image set for destination.
//
// The cells are one support plus the skin wide, so the 3^D cells around a particle hold every
// pair a list must keep (a periodic axis too short for three such cells keeps support-wide
// cells and the skin shrinks to what the cells allow, down to 0: lists rebuilt at every rate
// evaluation). All lists are rebuilt together when some moving particle has moved more than
// skin / 2 since the last build (a pair's distance changes by at most twice that). Each row is in
// the cell order of its source set, so sums run in the same order whatever the thread count; the
// lists and the positions they were built at are solver state (saved in checkpoints), so a
// restart sums in the same order as the uninterrupted run.

#include "core/CellList.h"
#include "core/Checkpoint.h"
#include "solvers/NeighbourList.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace tfsph {

template <int D> class NeighbourLists {
public:
    /// Skin as a fraction of the kernel support: lists of (1.1)^D more entries, rebuilt every ~10
    /// steps at the CFL limit (a particle moves < 0.2 % of the support per step at cfl 0.2 and a
    /// sound speed of 10 |v|max).
    static constexpr double kSkinFraction = 0.1;

    /// The cell grid of the box [lo, hi] for lists of kernel support `support`: cells support +
    /// skin wide where every periodic axis still holds three of them, else support wide.
    static Grid<D> cellGrid(const Vec<D>& lo, const Vec<D>& hi, double support,
                            const std::array<bool, D>& periodic);

    /// Takes the scene's sets (set k is moving[k] for k < moving.size(), else
    /// fixed[k - moving.size()]), sorts the fixed ones by cell and marks the lists stale. The
    /// sets must outlive this object, keep their addresses and lie in `grid` (from cellGrid).
    /// `selfPairs`: a particle is a neighbour of itself (r = 0) in its own set's list.
    /// `uncoupled`: pairs (phase a, wall set w) that do not interact (a wall set for some phases
    /// only): both of their lists stay empty. `images` (sets moving.size() + fixed.size(), ...)
    /// are remade by `remake(radius)` at every rebuild, radius the lists' (support + skin).
    void attach(const Grid<D>& grid, double support, const std::vector<ParticleSet<D>*>& moving,
                const std::vector<ParticleSet<D>*>& fixed, bool selfPairs,
                const std::vector<std::pair<std::size_t, std::size_t>>& uncoupled = {},
                const std::vector<ParticleSet<D>*>& images = {},
                std::function<void(double)> remake = {});

    /// Watches fixed set k (a wall set that a condition moves, an inlet's buffer) like a moving
    /// one: its displacement counts for the rebuild rule, and each rebuild sorts it again.
    void watch(std::size_t k) {
        watched_.push_back(k);
        invalidate();
    }

    /// Rebuilds every list (sorting the moving sets by cell) when stale(); true when it did.
    bool update();
    /// True when never built, a set's size changed, or a moving (or watched) particle has moved
    /// skin / 2.
    bool stale() const;
    /// Call after replacing or reordering particles from outside; moved or removed moving
    /// particles are noticed without it.
    void invalidate() { xAtBuild_.clear(); }

    /// The neighbours in set `src` of each particle of set `dst` (not both fixed, dst no image).
    const NeighbourList& operator()(std::size_t dst, std::size_t src) const {
        return lists_[dst * sets_.size() + src];
    }
    std::size_t sets() const { return sets_.size(); }
    std::size_t movingSets() const { return moving_; }
    double skin() const { return skin_; }
    double radius() const { return support_ + skin_; }
    long builds() const { return builds_; }
    std::size_t bytes() const;

    /// Records `<prefix>.built`, `.builds`, and when built `.positionsAtBuild<a>` and
    /// `.list<dst>_<src>` (see NeighbourList::save).
    void save(CheckpointWriter& out, const std::string& prefix) const;
    void load(CheckpointReader& in, const std::string& prefix);

private:
    bool kept(std::size_t dst, std::size_t src) const {
        const std::size_t images = moving_ + fixed_;
        return dst < moving_ || (dst < images && (src < moving_ || src >= images));
    }
    bool coupled(std::size_t dst, std::size_t src) const {
        return !uncoupled_[dst * sets_.size() + src];
    }
    void build();

    const Grid<D>* grid_ = nullptr;
    double support_ = 0.0, skin_ = 0.0;
    bool selfPairs_ = true;
    std::size_t moving_ = 0, fixed_ = 0;
    std::vector<ParticleSet<D>*> sets_;
    std::function<void(double)> remake_;
    std::vector<CellList<D>> cells_;
    std::vector<NeighbourList> lists_;          ///< dst * sets() + src
    std::vector<char> uncoupled_;               ///< dst * sets() + src: kept empty
    std::vector<std::size_t> watched_;          ///< the moving sets, then the watched walls
    std::vector<std::vector<Vec<D>>> xAtBuild_; ///< per watched set; empty: never built
    long builds_ = 0;
};

} // namespace tfsph
