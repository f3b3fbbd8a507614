// Results do not depend on the OpenMP thread count: 1 and 2 threads give bitwise-identical
// particles (every field, matched by id) after 150 dam-break steps, 2D and 3D; and the checksum
// of the whole solver state (every set, walls included, every field, ids and order) is the same
// for 1 thread, 2 threads and a repeated 2-thread run.

#include "core/Checkpoint.h"
#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "ThreadSupport.h"

#include <iostream>
#include <limits>

using namespace tfsph;

namespace {

template <int D> test::FieldsById runWith(const std::string& dir, int threads, int steps) {
    test::useThreads(threads);
    Case c(dir);
    Scene<D> s(c);
    for (int k = 0; k < steps; ++k) s.advance(std::numeric_limits<double>::infinity());
    test::useThreads(2);
    return test::fieldsById(s.phase());
}

template <int D> void expectBitwiseEqual(const std::string& dir) {
    test::expectBitwiseEqual(runWith<D>(dir, 1, 150), runWith<D>(dir, 2, 150));
}

/// FNV-1a of every record the solver saves after `steps` steps with `threads` threads.
std::uint64_t stateChecksum(const std::string& dir, int threads, int steps) {
    test::useThreads(threads);
    Case c(dir);
    auto s = makeSolver(c);
    for (int k = 0; k < steps; ++k) s->advance(std::numeric_limits<double>::infinity());
    CheckpointWriter w;
    s->saveState(w);
    test::useThreads(2);
    return fnv1a(w.records().data(), w.records().size());
}

void expectOneChecksum(const std::string& dir, int steps) {
    const auto one = stateChecksum(dir, 1, steps);
    EXPECT_EQ(stateChecksum(dir, 2, steps), one) << "2 threads differ from 1";
    EXPECT_EQ(stateChecksum(dir, 2, steps), one) << "a repeated run differs";
    std::cout << "state checksum after " << steps << " steps: " << std::hex << one << std::dec
              << "\n";
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRuns2D) {
    auto dir = test::copyTutorial("damBreak2D", "checksum2D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0028575");
    expectOneChecksum(dir, 100);
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRuns3D) {
    auto dir = test::copyTutorial("damBreak3D", "checksum3D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0057");
    test::setKey(dir, "system/sphSchemes", "timeIntegration", "{type: Verlet}");
    expectOneChecksum(dir, 60);
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRunsSoil2D) {
    expectOneChecksum(test::soilColumn("checksumSoil2D", 2), 100);
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRunsSoilOnCoulombWalls2D) {
    const std::string dir = test::soilColumn("checksumSoilCoulomb2D", 2);
    test::setKey(dir, "constant/boundaryConditions", "walls",
                 "{type: dynamic, wallFriction: {type: Coulomb}}");
    expectOneChecksum(dir, 100);
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRunsMixture2D) {
    expectOneChecksum(test::submergedColumn("checksumMixture2D"), 100);
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRunsOverflow2D) {
    expectOneChecksum(test::drainingColumn("determinismOverflow"), 70);
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRunsMirror2D) {
    expectOneChecksum(test::symmetricColumn("determinismMirrorWater", "water", true), 100);
    expectOneChecksum(test::symmetricColumn("determinismMirrorSoil", "soil", true), 100);
    expectOneChecksum(test::symmetricColumn("determinismMirrorMixture", "mixture", true), 100);
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRunsInlet2D) {
    expectOneChecksum(test::jetIntoPool("determinismInlet"), 100);
}

TEST(Determinism, StateChecksumSameForThreadsAndRepeatedRunsShifting2D) {
    expectOneChecksum(test::submergedJet("determinismShiftingLind", 2.0, "{type: Lind}"), 40);
    expectOneChecksum(test::submergedJet("determinismShiftingXu", 2.0, "{type: Xu}"), 40);
}

TEST(Determinism, OneAndTwoThreadsBitwiseIdentical2D) {
    auto dir = test::copyTutorial("damBreak2D", "determinism2D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0028575");
    expectBitwiseEqual<2>(dir);
}

TEST(Determinism, OneAndTwoThreadsBitwiseIdentical3D) {
    auto dir = test::copyTutorial("damBreak3D", "determinism3D");
    test::setKey(dir, "constant/geometry", "particleSpacing", "0.0057");
    expectBitwiseEqual<3>(dir);
}

} // namespace
