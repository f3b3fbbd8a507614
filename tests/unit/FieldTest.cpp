// Typed fields (core/Field.h): a declaration adds the field's storage (a tensor's components,
// an integrated field's rates), a name declared again with another kind or unit is refused,
// and checkpoints keep what is state and leave out what each rate evaluation recomputes.

#include "core/Checkpoint.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

using namespace tfsph;

namespace {

ParticleSet<2> soilLike() {
    ParticleSet<2> s("soil");
    s.append({Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0, 1)}, 0);
    s.declare({"stress", FieldKind::symmetricTensor, "Pa", true, true, true});
    s.declare({"meanStress", FieldKind::scalar, "Pa", false, true, true});
    s.declare({"acceleration", FieldKind::vector, "m/s^2", false, false, false});
    s.declare({"wallStress", FieldKind::symmetricTensor, "Pa", false, false, true});
    return s;
}

TEST(Field, DeclarationAddsComponentsAndRates) {
    const auto s = soilLike();
    for (const char* c : {"stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_xxRate",
                          "stress_xyRate", "meanStress", "wallStress_zz"})
        EXPECT_TRUE(s.scalars().count(c)) << c;
    EXPECT_FALSE(s.scalars().count("stress_xz")) << "2D keeps xx, yy, zz, xy";
    EXPECT_FALSE(s.scalars().count("meanStressRate")) << "not integrated";
    EXPECT_FALSE(s.scalars().count("wallStress_xxRate"));
    EXPECT_TRUE(s.vectors().count("acceleration"));
    EXPECT_EQ(s.scalar("stress_xx").size(), 3u);
    ASSERT_EQ(s.fields().size(), 4u);
    EXPECT_EQ(s.fields()[0].name, "stress");
}

TEST(Field, ANameMeansOneThing) {
    auto s = soilLike();
    s.declare({"meanStress", FieldKind::scalar, "Pa", false, true, true}); // the same again
    const auto m = test::errorOf([&] { s.declare({"meanStress", FieldKind::scalar, "-"}); });
    EXPECT_NE(m.find("field 'meanStress' of set 'soil' is declared as a scalar [Pa] and as a "
                     "scalar [-]"),
              std::string::npos)
        << m;
    EXPECT_NE(test::errorOf([&] {
                  s.declare({"drift", FieldKind::vector, "m/s", true});
              }).find("a vector field cannot be integrated"),
              std::string::npos);
}

TEST(Field, CheckpointsKeepStateAndLeaveOutWhatRatesRecompute) {
    auto s = soilLike();
    s.scalar("stress_xx")[1] = -5e4;
    s.scalar("stress_xxRate")[1] = 7.0;
    s.vector("acceleration")[2] = Vec<2>(1, 2);
    for (const char* kept : {"stress_xx", "meanStress", "position", "velocity", "mass"})
        EXPECT_TRUE(s.checkpointed(kept)) << kept;
    for (const char* left : {"stress_xxRate", "acceleration", "wallStress_xy"})
        EXPECT_FALSE(s.checkpointed(left)) << left;
    CheckpointWriter w;
    w.set(s);
    auto loaded = soilLike();
    CheckpointReader r(w.records(), "memory");
    r.set(loaded);
    r.finish();
    EXPECT_EQ(loaded.scalar("stress_xx")[1], -5e4);
    EXPECT_EQ(loaded.scalar("stress_xxRate")[1], 0.0) << "rates are not stored";
    EXPECT_EQ(loaded.vector("acceleration")[2], Vec<2>::Zero());
}

} // namespace
