#pragma once
// Dictionary: a yaml-cpp node with typed lookups, defaults from etc/, file:line in every
// error, and a record of which keys were read so that typos are reported (never ignored).

#include "core/Error.h"
#include "core/Types.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace tfsph {

/// A constraint on a looked-up value: a predicate and the text saying what is allowed.
template <class T> struct Allowed {
    std::function<bool(const T&)> ok;
    std::string text;
};

namespace allowed {
Allowed<double> positive();
Allowed<double> nonNegative();
Allowed<double> range(double lo, double hi, bool loOpen, bool hiOpen);
Allowed<int> atLeast(int lo);
Allowed<std::string> oneOf(std::vector<std::string> names);
} // namespace allowed

class Dictionary {
public:
    /// Parses a YAML file; a missing file or malformed YAML is an InputError naming the file.
    /// `defaults` holds the documented default values for this dictionary (from etc/).
    static Dictionary fromFile(const std::string& path, const std::string& displayName,
                               YAML::Node defaults = YAML::Node());
    static Dictionary fromString(const std::string& text, const std::string& displayName,
                                 YAML::Node defaults = YAML::Node());

    bool has(const std::string& key) const;
    /// The keys present in this dictionary's file, in file order (not its defaults'): for maps
    /// whose keys are names the user chooses, such as the phases.
    std::vector<std::string> keys() const;

    /// Value of `key`; falls back to the default from etc/, else the key is required.
    template <class T> T get(const std::string& key) const;
    template <class T> T get(const std::string& key, const Allowed<T>& check) const;
    /// Value of `key`, or `fallback` (for plugins, whose defaults live in their own code).
    template <class T> T getOr(const std::string& key, const T& fallback) const;
    template <int D> Vec<D> getVec(const std::string& key) const;

    /// Sub-dictionary (a YAML map); a missing one is empty unless defaults provide it.
    Dictionary sub(const std::string& key) const;
    /// A YAML sequence of maps, e.g. the particle blocks of constant/geometry; each entry
    /// gets `entryDefaults`.
    std::vector<Dictionary> list(const std::string& key,
                                 YAML::Node entryDefaults = YAML::Node()) const;

    /// Attaches another defaults node (a model's defaults, chosen by its `type`).
    Dictionary withDefaults(YAML::Node defaults) const;

    /// "file:line:col" of `key` (or of this dictionary when the key is absent).
    std::string where(const std::string& key = "") const;
    std::string path(const std::string& key) const;
    const std::string& file() const { return file_; }

    [[noreturn]] void fail(const std::string& key, const std::string& what) const;

    /// Every key present in the file but never read is an error (with a did-you-mean).
    void checkAllKeysUsed() const;

private:
    struct Shared {
        std::set<std::string> used;
        YAML::Node root;
    };
    Dictionary(YAML::Node node, YAML::Node defaults, std::string file, std::string prefix,
               std::shared_ptr<Shared> shared);
    YAML::Node lookup(const std::string& key, bool& fromDefaults) const;
    void markUsed(const std::string& key) const;
    void checkNode(const YAML::Node& node, const std::string& prefix,
                   std::vector<std::string>& unknown) const;
    template <class T> T convert(const YAML::Node& n, const std::string& key) const;

    YAML::Node node_;
    YAML::Node defaults_;
    std::string file_;
    std::string prefix_;
    std::shared_ptr<Shared> shared_;
};

std::string typeName(const std::string*);
std::string typeName(const double*);
std::string typeName(const int*);
std::string typeName(const bool*);
std::string typeName(const std::vector<std::string>*);
std::string typeName(const std::vector<double>*);

template <class T> T Dictionary::convert(const YAML::Node& n, const std::string& key) const {
    try {
        return n.as<T>();
    } catch (const YAML::Exception&) {
        std::string shown = n.IsScalar() ? "'" + n.Scalar() + "'" : "a non-scalar value";
        fail(key,
             fmt::format("expected {}, found {}", typeName(static_cast<const T*>(nullptr)), shown));
    }
}

template <class T> T Dictionary::get(const std::string& key) const {
    bool fromDefaults = false;
    YAML::Node n = lookup(key, fromDefaults);
    if (!n) fail(key, "required key is missing (it has no default)");
    return convert<T>(n, key);
}

template <class T> T Dictionary::get(const std::string& key, const Allowed<T>& check) const {
    T v = get<T>(key);
    if (!check.ok(v)) {
        if constexpr (std::is_arithmetic_v<T>)
            fail(key, fmt::format("value {} is out of range; allowed: {}", v, check.text));
        else
            fail(key, fmt::format("value '{}' is not allowed; allowed: {}", v, check.text));
    }
    return v;
}

template <class T> T Dictionary::getOr(const std::string& key, const T& fallback) const {
    bool fromDefaults = false;
    YAML::Node n = lookup(key, fromDefaults);
    if (!n) return fallback;
    return convert<T>(n, key);
}

template <int D> Vec<D> Dictionary::getVec(const std::string& key) const {
    auto v = get<std::vector<double>>(key);
    if (static_cast<int>(v.size()) != D)
        fail(key,
             fmt::format("expected a vector of {} numbers ({}D case), found {}", D, D, v.size()));
    Vec<D> out;
    for (int d = 0; d < D; ++d) out[d] = v[d];
    return out;
}

/// Levenshtein distance, for did-you-mean suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

} // namespace tfsph
