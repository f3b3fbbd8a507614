#pragma once
// Helpers of the thread-count determinism tests: run with a given OpenMP thread count, and
// compare every field of every particle bitwise.

#include "core/ParticleSet.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <map>
#include <vector>

namespace tfsph::test {

using FieldsById = std::map<Index, std::vector<double>>;

/// Sets the OpenMP thread count and expects a parallel region to get it.
inline void useThreads(int threads) {
    omp_set_num_threads(threads);
    int running = 0;
#pragma omp parallel
#pragma omp single
    running = omp_get_num_threads();
    EXPECT_EQ(running, threads) << "the comparison needs the thread count it asks for";
}

/// Every scalar and vector field of every particle of `set`, keyed by particle id.
template <int D> FieldsById fieldsById(const ParticleSet<D>& set) {
    FieldsById out;
    for (std::size_t i = 0; i < set.size(); ++i) {
        auto& row = out[set.id()[i]];
        for (const auto& [name, f] : set.scalars()) row.push_back(f[i]);
        for (const auto& [name, f] : set.vectors())
            for (int d = 0; d < D; ++d) row.push_back(f[i][d]);
    }
    return out;
}

inline void expectBitwiseEqual(const FieldsById& one, const FieldsById& two) {
    ASSERT_EQ(one.size(), two.size());
    for (const auto& [id, row] : one) {
        const auto& other = two.at(id);
        ASSERT_EQ(row.size(), other.size());
        EXPECT_EQ(std::memcmp(row.data(), other.data(), row.size() * sizeof(double)), 0)
            << "particle " << id;
    }
}

} // namespace tfsph::test
