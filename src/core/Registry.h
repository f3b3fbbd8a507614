#pragma once
// Run-time selection tables (OpenFOAM's addToRunTimeSelectionTable, in C++17).
// Each model registers itself with one line in its own .cpp:
//     TFSPH_REGISTER(EquationOfState, TaitEOS, "Tait", "Tait/Cole EOS, seed paper Eq. 9");
// A case names it by string (`type: Tait`); an unknown name lists every valid one.

#include "core/Defaults.h"
#include "core/Dictionary.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tfsph {

struct RegistryEntryInfo {
    std::string name;
    std::string description;
    std::string origin; ///< "built-in" or the plugin library that registered it
};

/// Index of every registry, for -listModels (OpenFOAM's foamToC).
class RegistryIndex {
public:
    using Lister = std::function<std::vector<RegistryEntryInfo>()>;
    static RegistryIndex& instance();
    void add(const std::string& category, Lister lister);
    std::map<std::string, std::vector<RegistryEntryInfo>> all() const;
    /// Origin tag stamped on registrations: the plugin loader sets it while a library loads.
    static std::string& currentOrigin();

private:
    std::map<std::string, std::vector<Lister>> listers_; ///< several for 2D and 3D tables
};

/// Selection table for models of interface `Base`, constructed from a Dictionary.
/// `Base::category()` names the table (the key under which etc/defaults/models.yaml
/// keeps each model's default parameters).
template <class Base> class Registry {
public:
    using Factory = std::function<std::unique_ptr<Base>(const Dictionary&)>;

    static Registry& instance() {
        static Registry registry;
        return registry;
    }

    bool add(const std::string& name, Factory factory, const std::string& description) {
        auto it = entries_.find(name);
        if (it != entries_.end())
            fmt::print(stderr, "Warning: {} '{}' from {} overrides the one from {}\n",
                       Base::category(), name, RegistryIndex::currentOrigin(),
                       it->second.info.origin);
        entries_[name] =
            Entry{std::move(factory), {name, description, RegistryIndex::currentOrigin()}};
        return true;
    }

    bool has(const std::string& name) const { return entries_.count(name) > 0; }

    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& kv : entries_) out.push_back(kv.first);
        return out;
    }

    std::vector<RegistryEntryInfo> list() const {
        std::vector<RegistryEntryInfo> out;
        for (const auto& kv : entries_) out.push_back(kv.second.info);
        return out;
    }

    /// Builds the model named by `dict`'s `key` entry, with its defaults attached.
    std::unique_ptr<Base> create(const Dictionary& dict, const std::string& key = "type") const {
        auto name = dict.get<std::string>(key);
        auto it = entries_.find(name);
        if (it == entries_.end()) {
            std::string hint = closest(name, names());
            dict.fail(key, fmt::format("unknown {} '{}'{}; valid names: {}. A model from a plugin "
                                       "needs its library in 'libs' of system/controlDict",
                                       Base::category(), name,
                                       hint.empty() ? "" : " (did you mean '" + hint + "'?)",
                                       fmt::join(names(), ", ")));
        }
        return it->second.make(dict.withDefaults(Defaults::model(Base::category(), name)));
    }

private:
    Registry() {
        RegistryIndex::instance().add(Base::category(), [this] { return list(); });
    }
    struct Entry {
        Factory make;
        RegistryEntryInfo info;
    };
    std::map<std::string, Entry> entries_;
};

} // namespace tfsph

#define TFSPH_CAT_(a, b) a##b
#define TFSPH_CAT(a, b) TFSPH_CAT_(a, b)

/// Registers `Derived` (constructible from a Dictionary) in the table of `Base`.
#define TFSPH_REGISTER(Base, Derived, name, description)                                           \
    namespace {                                                                                    \
    const bool TFSPH_CAT(tfsphRegistered_, __LINE__) = ::tfsph::Registry<Base>::instance().add(    \
        name,                                                                                      \
        [](const ::tfsph::Dictionary& d) -> std::unique_ptr<Base> {                                \
            return std::make_unique<Derived>(d);                                                   \
        },                                                                                         \
        description);                                                                              \
    }

/// Registers `Derived<2>` and `Derived<3>` in the tables of `Base<2>` and `Base<3>`.
#define TFSPH_REGISTER_DIM(Base, Derived, name, description)                                       \
    namespace {                                                                                    \
    const bool                                                                                     \
        TFSPH_CAT(tfsphRegistered2_, __LINE__) = ::tfsph::Registry<Base<2>>::instance().add(       \
            name,                                                                                  \
            [](const ::tfsph::Dictionary& d) -> std::unique_ptr<Base<2>> {                         \
                return std::make_unique<Derived<2>>(d);                                            \
            },                                                                                     \
            description);                                                                          \
    const bool                                                                                     \
        TFSPH_CAT(tfsphRegistered3_, __LINE__) = ::tfsph::Registry<Base<3>>::instance().add(       \
            name,                                                                                  \
            [](const ::tfsph::Dictionary& d) -> std::unique_ptr<Base<3>> {                         \
                return std::make_unique<Derived<3>>(d);                                            \
            },                                                                                     \
            description);                                                                          \
    }
