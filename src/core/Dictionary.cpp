#include "core/Dictionary.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace tfsph {

namespace allowed {
Allowed<double> positive() {
    return {[](const double& v) { return v > 0; }, "> 0"};
}
Allowed<double> nonNegative() {
    return {[](const double& v) { return v >= 0; }, ">= 0"};
}
Allowed<double> range(double lo, double hi, bool loOpen, bool hiOpen) {
    std::string text = fmt::format("{}{}, {}{}", loOpen ? "(" : "[", lo, hi, hiOpen ? ")" : "]");
    return {
        [=](const double& v) { return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi); },
        text};
}
Allowed<int> atLeast(int lo) {
    return {[lo](const int& v) { return v >= lo; }, fmt::format(">= {}", lo)};
}
Allowed<std::string> oneOf(std::vector<std::string> names) {
    std::string text = fmt::format("one of: {}", fmt::join(names, ", "));
    return {[names](const std::string& v) {
                return std::find(names.begin(), names.end(), v) != names.end();
            },
            text};
}
} // namespace allowed

std::string typeName(const std::string*) {
    return "a string";
}
std::string typeName(const double*) {
    return "a number";
}
std::string typeName(const int*) {
    return "an integer";
}
std::string typeName(const bool*) {
    return "true or false";
}
std::string typeName(const std::vector<std::string>*) {
    return "a list of strings";
}
std::string typeName(const std::vector<double>*) {
    return "a list of numbers";
}

namespace {
/// YAML allows a list or a map as a key ("{a: 1}: 2"); no dictionary has one, and every lookup
/// and message takes keys as names, so such a key is refused where it is (found by fuzzing).
void checkKeysAreNames(const YAML::Node& node, const std::string& displayName) {
    if (node.IsSequence())
        for (const auto& child : node) checkKeysAreNames(child, displayName);
    if (!node.IsMap()) return;
    for (const auto& kv : node) {
        if (!kv.first.IsScalar())
            inputError("{}:{}:{}: a key must be a plain name, found a {} used as a key",
                       displayName, kv.first.Mark().line + 1, kv.first.Mark().column + 1,
                       kv.first.IsMap() ? "dictionary" : "list or empty value");
        checkKeysAreNames(kv.second, displayName);
    }
}

YAML::Node parseOrThrow(const std::string& text, const std::string& displayName) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        inputError("{}:{}:{}: malformed YAML: {}", displayName, e.mark.line + 1, e.mark.column + 1,
                   e.msg);
    }
    if (root.IsNull() || !root.IsDefined()) return YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap())
        inputError("{}:{}: expected a dictionary of 'key: value' lines at the top level",
                   displayName, root.Mark().line + 1);
    checkKeysAreNames(root, displayName);
    return root;
}
} // namespace

Dictionary::Dictionary(YAML::Node node, YAML::Node defaults, std::string file, std::string prefix,
                       std::shared_ptr<Shared> shared)
    : node_(std::move(node)), defaults_(std::move(defaults)), file_(std::move(file)),
      prefix_(std::move(prefix)), shared_(std::move(shared)) {}

Dictionary Dictionary::fromFile(const std::string& path, const std::string& displayName,
                                YAML::Node defaults) {
    std::ifstream in(path);
    if (!in) inputError("{}: cannot open the file (it is missing or unreadable)", displayName);
    std::stringstream ss;
    ss << in.rdbuf();
    return fromString(ss.str(), displayName, std::move(defaults));
}

Dictionary Dictionary::fromString(const std::string& text, const std::string& displayName,
                                  YAML::Node defaults) {
    auto shared = std::make_shared<Shared>();
    shared->root = parseOrThrow(text, displayName);
    return Dictionary(shared->root, std::move(defaults), displayName, "", shared);
}

bool Dictionary::has(const std::string& key) const {
    const YAML::Node& n = node_;
    return n.IsMap() && n[key].IsDefined();
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> out;
    if (node_.IsMap())
        for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
    return out;
}

YAML::Node Dictionary::lookup(const std::string& key, bool& fromDefaults) const {
    markUsed(key);
    const YAML::Node& n = node_;
    if (n.IsMap() && n[key].IsDefined() && !n[key].IsNull()) {
        fromDefaults = false;
        return n[key];
    }
    const YAML::Node& d = defaults_;
    if (d.IsMap() && d[key].IsDefined()) {
        fromDefaults = true;
        return d[key];
    }
    return YAML::Node(YAML::NodeType::Undefined);
}

std::string Dictionary::path(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
}

void Dictionary::markUsed(const std::string& key) const {
    shared_->used.insert(path(key));
}

std::string Dictionary::where(const std::string& key) const {
    YAML::Mark mark = node_.Mark();
    if (!key.empty() && node_.IsMap())
        for (const auto& kv : node_)
            if (kv.first.as<std::string>() == key) mark = kv.first.Mark();
    if (mark.line < 0) return file_;
    return fmt::format("{}:{}:{}", file_, mark.line + 1, mark.column + 1);
}

void Dictionary::fail(const std::string& key, const std::string& what) const {
    inputError("{}: key '{}': {}", where(key), path(key), what);
}

Dictionary Dictionary::sub(const std::string& key) const {
    bool fromDefaults = false;
    YAML::Node n = lookup(key, fromDefaults);
    const YAML::Node& d = defaults_;
    YAML::Node subDefaults =
        (d.IsMap() && d[key].IsDefined() && d[key].IsMap()) ? d[key] : YAML::Node();
    if (!n)
        return Dictionary(YAML::Node(YAML::NodeType::Map), subDefaults, file_, path(key), shared_);
    if (!n.IsMap()) fail(key, "expected a sub-dictionary of 'key: value' entries");
    if (fromDefaults)
        return Dictionary(YAML::Node(YAML::NodeType::Map), n, file_, path(key), shared_);
    return Dictionary(n, subDefaults, file_, path(key), shared_);
}

std::vector<Dictionary> Dictionary::list(const std::string& key, YAML::Node entryDefaults) const {
    bool fromDefaults = false;
    YAML::Node n = lookup(key, fromDefaults);
    if (!n) fail(key, "required list is missing");
    if (!n.IsSequence()) fail(key, "expected a list ('- key: value' entries)");
    std::vector<Dictionary> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        if (!n[i].IsMap())
            inputError("{}:{}: key '{}[{}]': expected a dictionary", file_, n[i].Mark().line + 1,
                       path(key), i);
        out.push_back(
            Dictionary(n[i], entryDefaults, file_, fmt::format("{}[{}]", path(key), i), shared_));
    }
    return out;
}

Dictionary Dictionary::withDefaults(YAML::Node defaults) const {
    return Dictionary(node_, std::move(defaults), file_, prefix_, shared_);
}

void Dictionary::checkNode(const YAML::Node& node, const std::string& prefix,
                           std::vector<std::string>& unknown) const {
    if (node.IsSequence()) {
        for (std::size_t i = 0; i < node.size(); ++i)
            if (node[i].IsMap()) checkNode(node[i], fmt::format("{}[{}]", prefix, i), unknown);
        return;
    }
    if (!node.IsMap()) return;
    for (const auto& kv : node) {
        std::string key = kv.first.as<std::string>();
        std::string full = prefix.empty() ? key : prefix + "." + key;
        if (!shared_->used.count(full)) {
            std::vector<std::string> siblings;
            for (const auto& u : shared_->used) {
                auto dot = u.rfind('.');
                std::string parent = dot == std::string::npos ? "" : u.substr(0, dot);
                if (parent == prefix)
                    siblings.push_back(dot == std::string::npos ? u : u.substr(dot + 1));
            }
            std::string hint = closest(key, siblings);
            unknown.push_back(fmt::format("{}:{}:{}: unknown key '{}'{}", file_,
                                          kv.first.Mark().line + 1, kv.first.Mark().column + 1,
                                          full,
                                          hint.empty() ? "" : "; did you mean '" + hint + "'?"));
        } else {
            checkNode(kv.second, full, unknown);
        }
    }
}

void Dictionary::checkAllKeysUsed() const {
    std::vector<std::string> unknown;
    checkNode(shared_->root, "", unknown);
    if (!unknown.empty())
        inputError("{}\n(a key that is not read is a typo or belongs elsewhere; see "
                   "docs/caseReference.md)",
                   fmt::join(unknown, "\n"));
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min(
                {prev[j] + 1, cur[j - 1] + 1,
                 prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestD = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& c : candidates) {
        std::size_t d = editDistance(word, c);
        if (d < bestD) {
            bestD = d;
            best = c;
        }
    }
    return best;
}

} // namespace tfsph
