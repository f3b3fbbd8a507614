#include "boundaries/Overflow.h"

#include "boundaries/PlaneEntry.h"
#include "core/Checkpoint.h"
#include "core/Dictionary.h"
#include "core/Log.h"
#include "core/Registry.h"

#include <fmt/ranges.h>

namespace tfsph {

Overflow::Overflow(const Dictionary& dict) {
    interaction_ = readWallInteraction(dict);
    planeEntries_ = dict.list("removeBeyond");
    if (planeEntries_.empty())
        dict.fail("removeBeyond", "an overflow needs at least one plane {point: [...], normal: "
                                  "[...]} beyond which particles are removed");
}

void Overflow::configure(int dimension) {
    dimension_ = dimension;
    planes_.clear();
    for (const auto& e : planeEntries_) {
        const PlaneEntry p = readPlane(e, dimension, "an overflow plane",
                                       "it points out of the water, e.g. [0, 1] for a water level");
        planes_.push_back({p.normal, p.normal.dot(p.point)});
    }
}

template <int D> bool Overflow::beyond(const Vec<D>& x) const {
    for (const auto& p : planes_)
        if (p.normal.head<D>().dot(x) > p.offset) return true;
    return false;
}

template <int D> bool Overflow::remove(BoundaryStep<D>& s) {
    removedCount_.resize(s.phases.size(), 0);
    removedMass_.resize(s.phases.size(), 0.0);
    bool changed = false;
    for (std::size_t k = 0; k < s.phases.size(); ++k) {
        if (!s.actsOn[k]) continue;
        ParticleSet<D>& set = *s.phases[k];
        const auto& x = set.position();
        const auto& m = set.scalar("mass");
        std::vector<char> out(set.size(), 0);
        std::int64_t count = 0;
        double mass = 0.0;
        for (std::size_t i = 0; i < set.size(); ++i)
            if (beyond<D>(x[i])) out[i] = 1, ++count, mass += m[i];
        if (count == 0) continue;
        set.remove(out);
        removedCount_[k] += count;
        removedMass_[k] += mass;
        changed = true;
        Log::instance().writeFileOnly(fmt::format(
            "Overflow '{}' at t = {:.6g} s: removed {} particle(s) of phase {} ({:.6g} kg); since "
            "t = 0: {} particles, {:.6g} kg",
            s.name, s.time, count, s.phaseNames[k], mass, removedCount_[k], removedMass_[k]));
    }
    return changed;
}

std::string Overflow::describe() const {
    std::vector<std::string> planes;
    for (const auto& p : planes_)
        planes.push_back(fmt::format("x.({:.4g}) > {:.6g} m",
                                     fmt::join(p.normal.data(), p.normal.data() + dimension_, ", "),
                                     p.offset));
    return fmt::format("removes the particles beyond {}", fmt::join(planes, " or "));
}

void Overflow::saveState(CheckpointWriter& out, const std::string& prefix) const {
    out.array(prefix + ".removedCount", removedCount_);
    out.doubles(prefix + ".removedMass", removedMass_);
}

void Overflow::loadState(CheckpointReader& in, const std::string& prefix) {
    removedCount_ = in.array<std::int64_t>(prefix + ".removedCount");
    removedMass_ = in.doubles(prefix + ".removedMass");
}

TFSPH_REGISTER(BoundaryCondition, Overflow, "overflow",
               "dynamic wall particles that remove the particles beyond planes (a water level, an "
               "outlet)")

} // namespace tfsph
