#pragma once
// Copies particles of a set onto their images under an ImageMap (BoundaryCondition.h): scalar
// arrays as they are, positions (the integrators' copies "position0" too) as R x + b, every
// other vector as R v, and the components of every symmetric tensor field (with its rate and the
// integrators' copies: every group "<name>_xx<suffix>", ...) as R T R^T. The columns are looked
// up once, when the copier is made; copy() then touches arrays only.

#include "boundaries/BoundaryCondition.h"
#include "core/ParticleSet.h"

#include <array>
#include <set>
#include <string>
#include <vector>

namespace tfsph {

template <int D> class ImageCopy {
public:
    /// Columns of `from` into the same columns of `to` (which holds every array of `from`).
    ImageCopy(const ParticleSet<D>& from, ParticleSet<D>& to, const ImageMap<D>& map) : map_(map) {
        std::set<std::string> tensorParts;
        for (const auto& f : from.fields()) {
            if (f.kind != FieldKind::symmetricTensor) continue;
            const std::string first = SymmetricTensorLayout<D>::component(f.name, 0);
            for (const auto& kv : from.scalars())
                if (kv.first.rfind(first, 0) == 0)
                    addTensor(from, to, f.name, kv.first.substr(first.size()), tensorParts);
        }
        for (const auto& [name, column] : from.scalars())
            if (!tensorParts.count(name))
                scalars_.push_back({column.data(), to.scalar(name).data()});
        for (const auto& [name, column] : from.vectors())
            (name.rfind("position", 0) == 0 ? position_ : vectors_)
                .push_back({column.data(), to.vector(name).data()});
        fromId_ = from.id().data();
        toId_ = to.id().data();
    }

    /// Particle i of `from` onto particle k of `to` (i == k in the same set maps in place).
    void copy(std::size_t i, std::size_t k) const {
        toId_[k] = fromId_[i];
        for (const auto& c : scalars_) c.to[k] = c.from[i];
        for (const auto& c : position_) c.to[k] = map_.R * c.from[i] + map_.b;
        for (const auto& c : vectors_) c.to[k] = map_.R * c.from[i];
        using L = SymmetricTensorLayout<D>;
        for (const auto& t : tensors_) {
            Tensor3 T = Tensor3::Zero();
            for (int q = 0; q < L::count; ++q)
                T(L::row[q], L::col[q]) = T(L::col[q], L::row[q]) = t.from[q][i];
            Tensor3 R = Tensor3::Identity();
            R.template topLeftCorner<D, D>() = map_.R;
            const Tensor3 mapped = R * T * R.transpose();
            for (int q = 0; q < L::count; ++q) t.to[q][k] = mapped(L::row[q], L::col[q]);
        }
    }

private:
    template <class T> struct Column {
        const T* from;
        T* to;
    };
    struct TensorColumns {
        std::array<const double*, 6> from{};
        std::array<double*, 6> to{};
    };
    void addTensor(const ParticleSet<D>& from, ParticleSet<D>& to, const std::string& name,
                   const std::string& suffix, std::set<std::string>& parts) {
        TensorColumns t;
        for (int q = 0; q < SymmetricTensorLayout<D>::count; ++q) {
            const std::string c = SymmetricTensorLayout<D>::component(name, q) + suffix;
            t.from[q] = from.scalar(c).data();
            t.to[q] = to.scalar(c).data();
            parts.insert(c);
        }
        tensors_.push_back(t);
    }

    ImageMap<D> map_;
    std::vector<Column<double>> scalars_;
    std::vector<Column<Vec<D>>> position_, vectors_;
    std::vector<TensorColumns> tensors_;
    const Index* fromId_ = nullptr;
    Index* toId_ = nullptr;
};

/// Gives `image` every field and array of `phase` that it lacks (the structure its images need;
/// an integrator adds its copies to the phase after the scene is built).
template <int D> void matchStructure(const ParticleSet<D>& phase, ParticleSet<D>& image) {
    if (image.fields().size() != phase.fields().size())
        for (const auto& f : phase.fields()) image.declare(f);
    for (const auto& kv : phase.scalars())
        if (!image.scalars().count(kv.first)) image.addScalar(kv.first);
    for (const auto& kv : phase.vectors())
        if (!image.vectors().count(kv.first)) image.addVector(kv.first);
}

/// An empty set with every field and array of `phase`.
template <int D>
ParticleSet<D> imageStructure(const ParticleSet<D>& phase, const std::string& name) {
    ParticleSet<D> out(name);
    matchStructure(phase, out);
    return out;
}

} // namespace tfsph
