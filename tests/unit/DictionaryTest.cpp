// Dictionary and registry: typed lookups, defaults, and errors that name file, line and key.

#include "core/Dictionary.h"
#include "core/Registry.h"
#include "models/eos/EquationOfState.h"

#include <gtest/gtest.h>

using namespace tfsph;

namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Dictionary, TypedLookupAndDefaults) {
    auto d = Dictionary::fromString("a: 1.5\nn: 3\nname: x\nsub: {b: true}\nv: [1, 2]\n", "dict",
                                    YAML::Load("c: 7\nsub: {d: 2}"));
    EXPECT_DOUBLE_EQ(d.get<double>("a"), 1.5);
    EXPECT_EQ(d.get<int>("n"), 3);
    EXPECT_EQ(d.get<std::string>("name"), "x");
    EXPECT_DOUBLE_EQ(d.get<double>("c"), 7.0);
    EXPECT_TRUE(d.sub("sub").get<bool>("b"));
    EXPECT_EQ(d.sub("sub").get<int>("d"), 2);
    EXPECT_EQ(d.getVec<2>("v"), Vec<2>(1, 2));
    EXPECT_EQ(d.getOr<double>("missing", 4.0), 4.0);
}

TEST(Dictionary, MissingRequiredKeyNamesFileAndKey) {
    auto d = Dictionary::fromString("a: 1\n", "constant/phaseProperties");
    auto msg = errorOf([&] { d.get<double>("rho0"); });
    EXPECT_NE(msg.find("constant/phaseProperties"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'rho0'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("required"), std::string::npos) << msg;
}

TEST(Dictionary, WrongTypeNamesLineAndExpectedType) {
    auto d = Dictionary::fromString("a: 1\nrho0: heavy\n", "phaseProperties");
    auto msg = errorOf([&] { d.get<double>("rho0"); });
    EXPECT_NE(msg.find("phaseProperties:2:1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected a number"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'heavy'"), std::string::npos) << msg;
}

TEST(Dictionary, OutOfRangeNamesAllowedRange) {
    auto d = Dictionary::fromString("rho0: -1000\ncfl: 1.5\nnu: 0.5\n", "f");
    auto msg = errorOf([&] { d.get<double>("rho0", allowed::positive()); });
    EXPECT_NE(msg.find("f:1:1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
    msg = errorOf([&] { d.get<double>("cfl", allowed::range(0, 1, true, false)); });
    EXPECT_NE(msg.find("(0, 1]"), std::string::npos) << msg;
    msg = errorOf([&] { d.get<double>("nu", allowed::range(0, 0.5, false, true)); });
    EXPECT_NE(msg.find("[0, 0.5)"), std::string::npos) << msg;
}

TEST(Dictionary, UnknownKeyIsReportedWithSuggestion) {
    auto d = Dictionary::fromString("endTime: 1\nwriteIntervall: 0.1\n", "system/controlDict");
    d.get<double>("endTime");
    d.getOr<double>("writeInterval", 0.0);
    auto msg = errorOf([&] { d.checkAllKeysUsed(); });
    EXPECT_NE(msg.find("system/controlDict:2:1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown key 'writeIntervall'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'writeInterval'"), std::string::npos) << msg;
}

TEST(Dictionary, NestedUnknownKeyInList) {
    auto d = Dictionary::fromString("blocks:\n  - {name: a, mni: [0, 0]}\n", "constant/geometry");
    for (const auto& b : d.list("blocks")) {
        b.get<std::string>("name");
        b.getOr<std::vector<double>>("min", {});
    }
    auto msg = errorOf([&] { d.checkAllKeysUsed(); });
    EXPECT_NE(msg.find("blocks[0].mni"), std::string::npos) << msg;
    EXPECT_NE(msg.find("constant/geometry:2:"), std::string::npos) << msg;
}

// Found by tests/fuzz: a map used as a key made where() throw yaml-cpp's BadConversion.
TEST(Dictionary, KeyThatIsNotANameIsAClearError) {
    auto msg = errorOf(
        [] { Dictionary::fromString("walls:\n  - {name: a}\n  - {name: b, max: 1}: 2\n", "geo"); });
    EXPECT_NE(msg.find("geo:3:5: a key must be a plain name, found a dictionary used as a key"),
              std::string::npos)
        << msg;
    msg = errorOf([] { Dictionary::fromString("[1, 2]: 3\n", "x"); });
    EXPECT_NE(msg.find("x:1:1: a key must be a plain name"), std::string::npos) << msg;
}

TEST(Dictionary, MalformedYamlIsAClearError) {
    auto msg = errorOf([] { Dictionary::fromString("a: [1, 2\nb: 3\n", "system/sphSchemes"); });
    EXPECT_NE(msg.find("system/sphSchemes:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
    msg = errorOf([] { Dictionary::fromString("- just\n- a list\n", "x"); });
    EXPECT_NE(msg.find("top level"), std::string::npos) << msg;
    msg = errorOf([] { Dictionary::fromFile("/nonexistent/controlDict", "system/controlDict"); });
    EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST(Registry, UnknownNameListsEveryValidName) {
    auto d = Dictionary::fromString("eos: {type: Tiat}\n", "constant/phaseProperties");
    auto msg = errorOf([&] { Registry<EquationOfState>::instance().create(d.sub("eos")); });
    EXPECT_NE(msg.find("constant/phaseProperties:1:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown eos 'Tiat'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'Tait'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Tait, linear"), std::string::npos) << msg;
}

TEST(Registry, IndexListsEveryCategory) {
    auto all = RegistryIndex::instance().all();
    for (const char* cat : {"kernel", "eos", "viscosity", "artificialViscosity", "densityDiffusion",
                            "timeIntegration", "boundaryCondition", "shape"})
        EXPECT_TRUE(all.count(cat)) << cat;
    EXPECT_EQ(all["kernel"].size(), 2u);
    EXPECT_EQ(all["kernel"][0].origin, "built-in");
}

TEST(Registry, ModelDefaultsComeFromEtc) {
    auto d = Dictionary::fromString("eos: {type: Tait}\n", "p");
    auto eos = Registry<EquationOfState>::instance().create(d.sub("eos"));
    eos->setReference(1000, 10);
    // gamma = 7 from etc/defaults/models.yaml: p(1.01 rho0) = B (1.01^7 - 1), B = rho0 c0^2 / 7
    EXPECT_NEAR(eos->pressure(1010.0), 1000.0 * 100 / 7 * (std::pow(1.01, 7) - 1), 1e-9);
}

} // namespace
