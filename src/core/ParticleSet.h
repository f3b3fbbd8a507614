#pragma once
// A set of particles (one phase, or one wall set) stored as structure of arrays: every field
// is its own contiguous array, looked up by name once per loop (never per particle).

#include "core/Error.h"
#include "core/Field.h"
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

    /// Declares a physics field (core/Field.h) and adds its storage: the field, its components
    /// for a tensor, and "<name>Rate" (of each component) when it is integrated. A name
    /// declared again must have the same kind and unit.
    void declare(const FieldSpec& spec) {
        for (const auto& f : fields_)
            if (f.name == spec.name) {
                if (f.kind != spec.kind || f.unit != spec.unit)
                    runError("field '{}' of set '{}' is declared as a {} [{}] and as a {} [{}]",
                             spec.name, name_, kindName(f.kind), f.unit, kindName(spec.kind),
                             spec.unit);
                return;
            }
        if (spec.integrated && spec.kind == FieldKind::vector)
            runError("field '{}' of set '{}': a vector field cannot be integrated", spec.name,
                     name_);
        fields_.push_back(spec);
        for (const auto& c : storedScalars(spec)) {
            addScalar(c);
            if (spec.integrated) addScalar(c + "Rate");
        }
        if (spec.kind == FieldKind::vector) addVector(spec.name);
    }
    /// The declared fields, in declaration order.
    const std::vector<FieldSpec>& fields() const { return fields_; }
    /// The scalar arrays that hold a declared field: itself, or a tensor's components.
    static std::vector<std::string> storedScalars(const FieldSpec& spec) {
        if (spec.kind == FieldKind::vector) return {};
        if (spec.kind == FieldKind::scalar) return {spec.name};
        std::vector<std::string> out;
        for (int k = 0; k < SymmetricTensorLayout<D>::count; ++k)
            out.push_back(SymmetricTensorLayout<D>::component(spec.name, k));
        return out;
    }
    /// Whether checkpoints keep the array `f` of this set: not the arrays of a field declared
    /// with checkpointed false, nor the rates of an integrated one (each rate evaluation
    /// recomputes them before they are used); every other array, declared or not, is kept.
    bool checkpointed(const std::string& f) const {
        for (const auto& spec : fields_) {
            if (spec.kind == FieldKind::vector && spec.name == f) return spec.checkpointed;
            for (const auto& c : storedScalars(spec)) {
                if (c == f) return spec.checkpointed;
                if (spec.integrated && c + "Rate" == f) return false;
            }
        }
        return true;
    }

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
    std::vector<FieldSpec> fields_;
};

} // namespace tfsph
