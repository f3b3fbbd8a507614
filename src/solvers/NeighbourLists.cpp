#include "solvers/NeighbourLists.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tfsph {

template <int D>
Grid<D> NeighbourLists<D>::cellGrid(const Vec<D>& lo, const Vec<D>& hi, double support,
                                    const std::array<bool, D>& periodic) {
    const double wide = (1.0 + kSkinFraction) * support;
    bool fits = true;
    for (int d = 0; d < D; ++d)
        fits = fits && (!periodic[d] || std::floor((hi[d] - lo[d]) / wide) >= 3);
    return Grid<D>(lo, hi, fits ? wide : support, periodic);
}

template <int D>
void NeighbourLists<D>::attach(const Grid<D>& grid, double support,
                               const std::vector<ParticleSet<D>*>& moving,
                               const std::vector<ParticleSet<D>*>& fixed, bool selfPairs,
                               const std::vector<std::pair<std::size_t, std::size_t>>& uncoupled,
                               const std::vector<ParticleSet<D>*>& images,
                               std::function<void(double)> remake) {
    grid_ = &grid;
    support_ = support;
    selfPairs_ = selfPairs;
    // The skin is what the cells allow beyond the support, at most kSkinFraction of it.
    skin_ = kSkinFraction * support;
    for (int d = 0; d < D; ++d)
        if (grid.count(d) > 1) skin_ = std::min(skin_, grid.cellSize(d) - support);
    skin_ = std::max(skin_, 0.0);
    moving_ = moving.size();
    fixed_ = fixed.size();
    sets_ = moving;
    sets_.insert(sets_.end(), fixed.begin(), fixed.end());
    sets_.insert(sets_.end(), images.begin(), images.end());
    remake_ = std::move(remake);
    watched_.clear();
    for (std::size_t a = 0; a < moving_; ++a) watched_.push_back(a);
    cells_.assign(sets_.size(), CellList<D>());
    lists_.assign(sets_.size() * sets_.size(), NeighbourList());
    uncoupled_.assign(sets_.size() * sets_.size(), 0);
    for (const auto& [a, w] : uncoupled) {
        uncoupled_[a * sets_.size() + w] = 1;
        uncoupled_[w * sets_.size() + a] = 1;
    }
    for (std::size_t k = moving_; k < moving_ + fixed_; ++k) cells_[k].build(grid, *sets_[k]);
    invalidate();
}

template <int D> bool NeighbourLists<D>::stale() const {
    if (xAtBuild_.size() != watched_.size()) return true;
    for (std::size_t a = 0; a < sets_.size(); ++a)
        for (std::size_t b = 0; b < sets_.size(); ++b)
            if (kept(a, b) && (*this)(a, b).queries() != sets_[a]->size()) return true;
    double moved2 = 0.0;
    for (std::size_t q = 0; q < watched_.size(); ++q) {
        const auto& x = sets_[watched_[q]]->position();
        const auto& x0 = xAtBuild_[q];
        if (x0.size() != x.size()) return true;
        const auto n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(static) reduction(max : moved2)
        for (std::ptrdiff_t i = 0; i < n; ++i)
            moved2 = std::max(moved2, (x[i] - x0[i]).squaredNorm());
    }
    // A pair's distance changes by at most twice the largest displacement.
    return 4.0 * moved2 >= skin_ * skin_;
}

template <int D> bool NeighbourLists<D>::update() {
    if (!stale()) return false;
    build();
    return true;
}

template <int D> void NeighbourLists<D>::build() {
    // Fixed sets are in cell order since attach: their build only recounts the cells. Images
    // are remade from the sorted moving sets, then sorted.
    const double radius = support_ + skin_, r2 = radius * radius;
    for (std::size_t k = 0; k < moving_; ++k) cells_[k].build(*grid_, *sets_[k]);
    if (remake_) remake_(radius);
    for (std::size_t k = moving_; k < sets_.size(); ++k) cells_[k].build(*grid_, *sets_[k]);
    xAtBuild_.resize(watched_.size());
    for (std::size_t q = 0; q < watched_.size(); ++q) xAtBuild_[q] = sets_[watched_[q]]->position();
    for (std::size_t a = 0; a < sets_.size(); ++a) {
        const auto& xa = sets_[a]->position();
        auto at = [&](std::size_t i) -> const Vec<D>& { return xa[i]; };
        for (std::size_t b = 0; b < sets_.size(); ++b) {
            auto& list = lists_[a * sets_.size() + b];
            if (kept(a, b) && !coupled(a, b))
                list.clear(xa.size());
            else if (kept(a, b))
                list.template build<D>(xa.size(), at, cells_[b], sets_[b]->position().data(), r2,
                                       a == b && !selfPairs_);
        }
    }
    ++builds_;
}

template <int D> std::size_t NeighbourLists<D>::bytes() const {
    std::size_t b = 0;
    for (const auto& l : lists_) b += l.bytes();
    for (const auto& x : xAtBuild_) b += x.capacity() * sizeof(Vec<D>);
    return b;
}

template <int D>
void NeighbourLists<D>::save(CheckpointWriter& out, const std::string& prefix) const {
    const bool built = xAtBuild_.size() == watched_.size();
    out.integer(prefix + ".built", built ? 1 : 0);
    out.integer(prefix + ".builds", builds_);
    if (!built) return;
    for (std::size_t q = 0; q < watched_.size(); ++q) {
        std::vector<double> flat;
        flat.reserve(D * xAtBuild_[q].size());
        for (const auto& x : xAtBuild_[q]) flat.insert(flat.end(), x.data(), x.data() + D);
        out.array(fmt::format("{}.positionsAtBuild{}", prefix, watched_[q]), flat);
    }
    for (std::size_t a = 0; a < sets_.size(); ++a)
        for (std::size_t b = 0; b < sets_.size(); ++b)
            if (kept(a, b)) (*this)(a, b).save(out, fmt::format("{}.list{}_{}", prefix, a, b));
}

template <int D> void NeighbourLists<D>::load(CheckpointReader& in, const std::string& prefix) {
    const bool built = in.integer(prefix + ".built") != 0;
    builds_ = in.integer(prefix + ".builds");
    invalidate();
    if (!built) return;
    xAtBuild_.resize(watched_.size());
    for (std::size_t q = 0; q < watched_.size(); ++q) {
        const auto flat =
            in.array<double>(fmt::format("{}.positionsAtBuild{}", prefix, watched_[q]));
        xAtBuild_[q].resize(flat.size() / D);
        for (std::size_t i = 0; i < xAtBuild_[q].size(); ++i)
            for (int d = 0; d < D; ++d) xAtBuild_[q][i][d] = flat[D * i + d];
    }
    for (std::size_t a = 0; a < sets_.size(); ++a)
        for (std::size_t b = 0; b < sets_.size(); ++b)
            if (kept(a, b))
                lists_[a * sets_.size() + b].load(in, fmt::format("{}.list{}_{}", prefix, a, b));
}

template class NeighbourLists<2>;
template class NeighbourLists<3>;

} // namespace tfsph
