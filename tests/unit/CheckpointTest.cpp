// Checkpoint records: every kind round-trips exactly; a particle set comes back with its count,
// ids and every field; a set of other fields, a missing or an unread record, and a damaged file
// are refused with a message saying which.

#include "core/Checkpoint.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>
#include <limits>

using namespace tfsph;

namespace {

ParticleSet<3> sampleSet(std::size_t n) {
    ParticleSet<3> s("water");
    std::vector<Vec<3>> x;
    for (std::size_t i = 0; i < n; ++i) x.emplace_back(0.1 * i, -1.0 / (i + 1), 1e-300 * i);
    s.append(x, 40);
    auto& rho = s.addScalar("density");
    for (std::size_t i = 0; i < n; ++i) rho[i] = 1000.0 + std::sqrt(2.0) * i;
    auto& a = s.addVector("acceleration");
    a.back() = Vec<3>(std::numeric_limits<double>::denorm_min(), -0.0, 3);
    return s;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Checkpoint, RecordsRoundTripBitwise) {
    CheckpointWriter w;
    w.scalar("time", 0.1 + 0.2);
    w.integer("step", -1234567890123);
    w.doubles("list", {1.5, -0.0, 1e308});
    w.strings("names", {"", "water", "a b"});
    w.array("rows", std::vector<std::uint32_t>{7, 0, 4294967295u});
    const auto original = sampleSet(5);
    w.set(original);
    CheckpointReader r(w.records(), "memory");
    EXPECT_EQ(r.scalar("time"), 0.1 + 0.2);
    EXPECT_EQ(r.integer("step"), -1234567890123);
    EXPECT_EQ(r.doubles("list"), (std::vector<double>{1.5, -0.0, 1e308}));
    EXPECT_EQ(r.strings("names"), (std::vector<std::string>{"", "water", "a b"}));
    EXPECT_NE(messageOf([&] { r.array<double>("rows"); }).find("elements of 4 bytes"),
              std::string::npos);
    EXPECT_EQ(r.array<std::uint32_t>("rows"), (std::vector<std::uint32_t>{7, 0, 4294967295u}));
    auto loaded = sampleSet(2); // another count: loading sets it
    r.set(loaded);
    r.finish();
    ASSERT_EQ(loaded.size(), 5u);
    EXPECT_EQ(loaded.id(), original.id());
    EXPECT_EQ(loaded.scalar("density"), original.scalar("density"));
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(loaded.position()[i], original.position()[i]);
        EXPECT_EQ(loaded.vector("acceleration")[i], original.vector("acceleration")[i]);
    }
}

TEST(Checkpoint, SetWithOtherFieldsIsRefused) {
    CheckpointWriter w;
    w.set(sampleSet(3));
    auto other = sampleSet(3);
    other.addScalar("pressure");
    CheckpointReader r(w.records(), "memory");
    auto m = messageOf([&] { r.set(other); });
    EXPECT_NE(m.find("set 'water' lacks scalar fields of this solver"), std::string::npos) << m;
    ParticleSet<3> fewer("water");
    fewer.addScalar("density");
    CheckpointReader r2(w.records(), "memory");
    m = messageOf([&] { r2.set(fewer); });
    EXPECT_NE(m.find("stores the vector field 'acceleration', which this solver does not have"),
              std::string::npos)
        << m;
}

TEST(Checkpoint, MissingAndUnreadRecordsAreRefused) {
    CheckpointWriter w;
    w.scalar("time", 1.0);
    w.integer("Verlet.step", 3);
    CheckpointReader r(w.records(), "memory");
    EXPECT_NE(messageOf([&] { r.integer("time"); }).find("has no record 'time'"), std::string::npos)
        << "a record of another type does not count";
    r.scalar("time");
    EXPECT_NE(messageOf([&] { r.finish(); }).find("records Verlet.step were not read"),
              std::string::npos);
}

TEST(Checkpoint, FileKeepsIdentityAndDetectsEveryTruncation) {
    const auto dir = test::scratchDir("checkpointFile");
    CheckpointIdentity id{buildIdentity(), 3, {{"system/controlDict", "00ff"}}};
    CheckpointWriter w;
    w.set(sampleSet(4));
    w.writeFile(dir + "/a.ckpt", id);
    auto r = CheckpointReader::fromFile(dir + "/a.ckpt", id);
    auto s = sampleSet(1);
    r.set(s);
    EXPECT_EQ(s.size(), 4u);
    const std::string bytes = test::readFile(dir + "/a.ckpt");
    for (std::size_t cut = 0; cut < bytes.size(); cut += 7) {
        std::ofstream(dir + "/cut.ckpt", std::ios::binary) << bytes.substr(0, cut);
        EXPECT_FALSE(messageOf([&] { CheckpointReader::fromFile(dir + "/cut.ckpt", id); }).empty())
            << "a file cut at byte " << cut << " was accepted";
    }
}

TEST(Checkpoint, DirectoryFindsLatestAndKeepsTheNewest) {
    const auto dir = test::scratchDir("checkpointDir");
    CheckpointDirectory d(dir);
    for (long step : {5, 120, 40})
        test::writeFile(dir, "checkpoint/" + test::fs::path(d.pathFor(step)).filename().string(),
                        "x");
    test::writeFile(dir, "checkpoint/.step_000000200.ckpt.tmp1", "half");
    EXPECT_EQ(d.latest(), d.pathFor(120));
    d.prune(120, 2);
    EXPECT_FALSE(test::fs::exists(d.pathFor(5)));
    EXPECT_TRUE(test::fs::exists(d.pathFor(40)));
    EXPECT_TRUE(test::fs::exists(d.pathFor(120)));
    EXPECT_FALSE(test::fs::exists(dir + "/checkpoint/.step_000000200.ckpt.tmp1"));
}

} // namespace
