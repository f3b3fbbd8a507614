#pragma once
// One Verlet neighbour list with a skin: for each particle of a query set, the particles of a
// target set closer than support + skin, found through the target's cell list (NeighbourLists.h
// keeps one per ordered pair of sets of a scene, with the skin and the rebuild rule). A list stays
// valid while no particle has moved more than skin / 2 since it was built, so the cell sort and
// the candidate tests (about 3x more candidates than neighbours) run once every several steps
// instead of at every rate evaluation. Compressed rows: the neighbours of query i are
// j[start[i]] .. j[start[i+1]-1], in the cell list's order, so sums run in the same order
// whatever the thread count.

#include "core/CellList.h"
#include "core/Checkpoint.h"

#include <cstdint>
#include <vector>

namespace tfsph {

class NeighbourList {
public:
    /// Rebuilds the lists of `n` query points q(i) (a Vec<D>) against `cells`, whose target
    /// positions are x (the sorted set), keeping pairs closer than sqrt(radius2); with
    /// `skipSelf` (query and target are one set) a particle is not its own neighbour.
    template <int D, class Q>
    void build(std::size_t n, Q&& q, const CellList<D>& cells, const Vec<D>* x, double radius2,
               bool skipSelf = false) {
        count_.assign(n + 1, 0);
        const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < m; ++i) {
            std::uint32_t c = 0;
            cells.forCandidates(q(i), x, [&](std::size_t j, const Vec<D>&, double r2) {
                c += r2 < radius2 && !(skipSelf && j == static_cast<std::size_t>(i));
            });
            count_[i + 1] = c;
        }
        for (std::size_t i = 0; i < n; ++i) count_[i + 1] += count_[i];
        j_.resize(count_[n]);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < m; ++i) {
            std::uint32_t* out = j_.data() + count_[i];
            cells.forCandidates(q(i), x, [&](std::size_t j, const Vec<D>&, double r2) {
                if (r2 < radius2 && !(skipSelf && j == static_cast<std::size_t>(i)))
                    *out++ = static_cast<std::uint32_t>(j);
            });
        }
    }

    /// `n` query points without neighbours: the list of a pair of sets that do not interact.
    void clear(std::size_t n) {
        count_.assign(n + 1, 0);
        j_.clear();
    }

    const std::uint32_t* begin(std::size_t i) const {
        return j_.data() + count_[i];
    }
    std::size_t size(std::size_t i) const {
        return count_[i + 1] - count_[i];
    }
    std::size_t queries() const {
        return count_.empty() ? 0 : count_.size() - 1;
    }
    std::size_t entries() const {
        return j_.size();
    }
    /// The lists are solver state between rebuilds: a restart must sum in the same order.
    void save(CheckpointWriter& out, const std::string& name) const {
        out.array(name + ".rows", count_);
        out.array(name + ".neighbours", j_);
    }
    void load(CheckpointReader& in, const std::string& name) {
        count_ = in.array<std::size_t>(name + ".rows");
        j_ = in.array<std::uint32_t>(name + ".neighbours");
    }
    std::size_t bytes() const {
        return count_.capacity() * sizeof(std::size_t) + j_.capacity() * sizeof(std::uint32_t);
    }

private:
    std::vector<std::size_t> count_; ///< row starts
    std::vector<std::uint32_t> j_;
};

} // namespace tfsph
