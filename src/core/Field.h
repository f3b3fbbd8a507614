#pragma once
// Typed fields: every physics field of a particle set is declared once, with its kind (scalar,
// vector, symmetric tensor), its unit and what the run does with it: integrated in time (by its
// "<name>Rate"), kept in checkpoints, written to the VTK output. A symmetric tensor is stored
// as scalar components "<name>_xx", ... (the six of 3D; 2D keeps xx, yy, zz, xy: plane strain
// has a zz stress) and written as one 3x3 tensor array. A name means one thing: declaring it
// again with another kind or unit is an error.

#include <array>
#include <string>

namespace tfsph {

enum class FieldKind { scalar, vector, symmetricTensor };

struct FieldSpec {
    std::string name;
    FieldKind kind = FieldKind::scalar;
    std::string unit; ///< SI, "-" for a dimensionless field
    bool integrated = false;
    bool checkpointed = true; ///< false for what each rate evaluation recomputes first
    bool written = false;
};

/// The stored components of a symmetric tensor field in D dimensions.
template <int D> struct SymmetricTensorLayout {
    static constexpr int count = D == 2 ? 4 : 6;
    static constexpr std::array<const char*, 6> suffixes = {"_xx", "_yy", "_zz",
                                                            "_xy", "_xz", "_yz"};
    static constexpr std::array<int, 6> row = {0, 1, 2, 0, 0, 1};
    static constexpr std::array<int, 6> col = {0, 1, 2, 1, 2, 2};
    static std::string component(const std::string& name, int k) { return name + suffixes[k]; }
};

inline const char* kindName(FieldKind k) {
    return k == FieldKind::scalar ? "scalar" : k == FieldKind::vector ? "vector" : "tensor";
}

} // namespace tfsph
