#pragma once
// A set of particles (one phase, or one wall set) stored as structure of arrays: every field
// is its own contiguous array, looked up by name once per loop (never per particle).

#include "core/Error.h"
#include "core/Types.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace tfsph {

template <int D> class ParticleSet {
public:
    using VectorField = std::vector<Vec<D>>;
    using ScalarField = std::vector<double>;

    explicit ParticleSet(std::string name) : name_(std::move(name)) {
        addVector("position");
        addVector("velocity");
        addScalar("mass");
    }

    const std::string& name() const { return name_; }
    std::size_t size() const { return id_.size(); }

    ScalarField& addScalar(const std::string& f, double init = 0.0) {
        auto& a = scalars_[f];
        a.resize(size(), init);
        return a;
    }
    VectorField& addVector(const std::string& f) {
        auto& a = vectors_[f];
        a.resize(size(), Vec<D>::Zero());
        return a;
    }

    ScalarField& scalar(const std::string& f) { return find(scalars_, f); }
    const ScalarField& scalar(const std::string& f) const { return find(scalars_, f); }
    VectorField& vector(const std::string& f) { return find(vectors_, f); }
    const VectorField& vector(const std::string& f) const { return find(vectors_, f); }
    VectorField& position() { return vector("position"); }
    const VectorField& position() const { return vector("position"); }

    std::vector<Index>& id() { return id_; }
    const std::vector<Index>& id() const { return id_; }

    const std::map<std::string, ScalarField>& scalars() const { return scalars_; }
    const std::map<std::string, VectorField>& vectors() const { return vectors_; }

    /// Appends particles at `positions` with consecutive ids from `firstId`; other fields zero.
    void append(const std::vector<Vec<D>>& positions, Index firstId) {
        std::size_t n0 = size();
        for (std::size_t k = 0; k < positions.size(); ++k)
            id_.push_back(firstId + static_cast<Index>(k));
        for (auto& kv : scalars_) kv.second.resize(size(), 0.0);
        for (auto& kv : vectors_) kv.second.resize(size(), Vec<D>::Zero());
        std::copy(positions.begin(), positions.end(), vectors_["position"].begin() + n0);
    }

    /// Sets the particle count to `n` (a checkpoint being loaded): every field and the ids are
    /// resized together, new entries zero, so that the caller can fill them.
    void resize(std::size_t n) {
        id_.resize(n, 0);
        for (auto& kv : scalars_) kv.second.resize(n, 0.0);
        for (auto& kv : vectors_) kv.second.resize(n, Vec<D>::Zero());
    }

    /// Removes the particles whose flag is true (outlets, escaped particles), keeping order.
    void remove(const std::vector<char>& flagged) {
        std::vector<std::size_t> keep;
        for (std::size_t i = 0; i < size(); ++i)
            if (!flagged[i]) keep.push_back(i);
        gather(keep);
    }

    /// Reorders every field: new particle k is old particle order[k] (sorting by cell).
    void gather(const std::vector<std::size_t>& order) {
        gatherInto(id_, order);
        for (auto& kv : scalars_) gatherInto(kv.second, order);
        for (auto& kv : vectors_) gatherInto(kv.second, order);
    }

private:
    template <class Map> static auto& find(Map& m, const std::string& f) {
        auto it = m.find(f);
        if (it == m.end()) runError("particle field '{}' does not exist", f);
        return it->second;
    }
    template <class V> static void gatherInto(V& field, const std::vector<std::size_t>& order) {
        V out(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) out[k] = field[order[k]];
        field.swap(out);
    }

    std::string name_;
    std::vector<Index> id_;
    std::map<std::string, ScalarField> scalars_;
    std::map<std::string, VectorField> vectors_;
};

} // namespace tfsph
