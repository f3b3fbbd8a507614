// The case reference stays complete: every key of etc/defaults/*.yaml (for models.yaml every
// category, model and parameter), every key the defaults files name as required in a comment,
// and every registered model appear in docs/caseReference.md, in the section of their
// dictionary or model category, as `key` in backticks (or a dotted path ending in it). Adding a
// key or a model without documenting it fails here. And the project stands alone: no tracked
// file points outside it (a sibling checkout's shared/ or an absolute machine path).

#include "core/Registry.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = TFSPH_TEST_SOURCE_DIR;
const fs::path kReference = kSource / "docs" / "caseReference.md";
const fs::path kDefaults = kSource / "etc" / "defaults";

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.rfind(prefix, 0) == 0;
}
bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Markdown heading level of a line (0: not a heading).
int headingLevel(const std::string& l) {
    std::size_t k = 0;
    while (k < l.size() && l[k] == '#') ++k;
    return (k > 0 && k < l.size() && l[k] == ' ') ? static_cast<int>(k) : 0;
}

/// One section of the reference: its heading and the text lines up to the next heading of the
/// same or a higher level, without fenced code blocks (a key must be documented in prose or a
/// table, not only appear in an example).
struct Section {
    std::string heading;
    std::vector<std::string> body;
    bool found = false;
};

template <class Match> Section findSection(const std::vector<std::string>& doc, Match match) {
    Section s;
    bool fence = false;
    int level = 0;
    for (const auto& l : doc) {
        if (startsWith(l, "```")) {
            fence = !fence;
            continue;
        }
        if (fence) continue;
        const int h = headingLevel(l);
        if (s.found) {
            if (h > 0 && h <= level) break;
            s.body.push_back(l);
        } else if (h > 0 && match(l)) {
            s.found = true;
            s.heading = l;
            level = h;
        }
    }
    return s;
}

/// Every `code span` of the section's lines.
std::set<std::string> spans(const Section& s) {
    std::set<std::string> out;
    for (const auto& l : s.body) {
        std::vector<std::string> parts;
        std::string cur;
        for (char c : l) {
            if (c == '`') {
                parts.push_back(cur);
                cur.clear();
            } else {
                cur += c;
            }
        }
        parts.push_back(cur);
        for (std::size_t k = 1; k + 1 < parts.size(); k += 2) out.insert(parts[k]);
    }
    return out;
}

bool documented(const std::set<std::string>& sp, const std::string& key) {
    for (const auto& s : sp)
        if (s == key || endsWith(s, "." + key)) return true;
    return false;
}

/// Keys named as required in comments of a defaults file ("# endTime [s] required: ..."): the
/// identifiers of the comment before any '[' and before the word "required".
std::vector<std::pair<std::size_t, std::vector<std::string>>>
requiredInComments(const std::string& text) {
    std::vector<std::pair<std::size_t, std::vector<std::string>>> out;
    const auto ls = lines(text);
    for (std::size_t n = 0; n < ls.size(); ++n) {
        auto hash = ls[n].find('#');
        if (hash == std::string::npos) continue;
        std::string c = ls[n].substr(hash + 1);
        auto req = c.find("required");
        if (req == std::string::npos) continue;
        c = c.substr(0, req);
        c = c.substr(0, c.find('['));
        std::vector<std::string> ids;
        std::string cur;
        for (char ch : c + " ") {
            if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') {
                cur += ch;
            } else {
                if (!cur.empty() && !std::isdigit(static_cast<unsigned char>(cur[0])))
                    ids.push_back(cur);
                cur.clear();
            }
        }
        if (!ids.empty()) out.emplace_back(n, ids);
    }
    return out;
}

void collectKeys(const YAML::Node& node, const std::string& prefix,
                 std::vector<std::string>& keys) {
    if (node.IsSequence()) {
        for (const auto& e : node) collectKeys(e, prefix + "[]", keys);
        return;
    }
    if (!node.IsMap()) return;
    for (const auto& kv : node) {
        const auto key = kv.first.as<std::string>();
        keys.push_back(key);
        collectKeys(kv.second, prefix.empty() ? key : prefix + "." + key, keys);
    }
}

std::vector<fs::path> defaultsFiles() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(kDefaults))
        if (e.path().extension() == ".yaml") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::string> reference() {
    EXPECT_TRUE(fs::exists(kReference)) << kReference;
    return lines(readText(kReference));
}

/// The "## `system/controlDict`" section of a case dictionary.
Section dictionarySection(const std::vector<std::string>& doc, const std::string& name) {
    return findSection(doc, [&](const std::string& l) {
        return headingLevel(l) == 2 && startsWith(l, "## `") &&
               l.find("/" + name + "`") != std::string::npos;
    });
}

/// The "### `eos`" section of a model category.
Section categorySection(const std::vector<std::string>& doc, const std::string& category) {
    return findSection(
        doc, [&](const std::string& l) { return startsWith(l, "### `" + category + "`"); });
}

TEST(Docs, EveryDictionaryKeyIsInTheCaseReference) {
    const auto doc = reference();
    int files = 0;
    for (const auto& file : defaultsFiles()) {
        const std::string name = file.stem().string();
        if (name == "models") continue;
        ++files;
        const Section s = dictionarySection(doc, name);
        ASSERT_TRUE(s.found) << "docs/caseReference.md has no section '## `system/" << name
                             << "`' or '## `constant/" << name << "`' for " << file;
        const auto sp = spans(s);
        std::vector<std::string> keys;
        collectKeys(YAML::LoadFile(file.string()), "", keys);
        for (const auto& [line, ids] : requiredInComments(readText(file)))
            keys.insert(keys.end(), ids.begin(), ids.end());
        for (const auto& k : keys)
            EXPECT_TRUE(documented(sp, k))
                << "key '" << k << "' of " << file.filename().string() << " is not documented as `"
                << k << "` in section '" << s.heading << "' of docs/caseReference.md";
    }
    EXPECT_GE(files, 5);
}

TEST(Docs, EveryModelAndParameterOfModelsYamlIsInTheCaseReference) {
    const auto doc = reference();
    const fs::path file = kDefaults / "models.yaml";
    const YAML::Node models = YAML::LoadFile(file.string());
    ASSERT_TRUE(models.IsMap());
    for (const auto& cat : models) {
        const auto category = cat.first.as<std::string>();
        const Section s = categorySection(doc, category);
        ASSERT_TRUE(s.found) << "docs/caseReference.md has no section '### `" << category << "`'";
        const auto sp = spans(s);
        for (const auto& model : cat.second) {
            const auto name = model.first.as<std::string>();
            EXPECT_TRUE(documented(sp, name))
                << category << " model '" << name << "' is not documented as `" << name
                << "` in section '" << s.heading << "'";
            std::vector<std::string> params;
            collectKeys(model.second, "", params);
            for (const auto& p : params)
                EXPECT_TRUE(documented(sp, p))
                    << "parameter '" << p << "' of " << category << " model '" << name
                    << "' is not documented in section '" << s.heading << "'";
        }
    }
    // Parameters named as required in comments, checked in the section of their category.
    std::string category;
    const auto text = lines(readText(file));
    const auto required = requiredInComments(readText(file));
    std::size_t next = 0;
    for (std::size_t n = 0; n < text.size(); ++n) {
        const auto& l = text[n];
        if (!l.empty() && l[0] != ' ' && l[0] != '#' && l.find(':') != std::string::npos)
            category = l.substr(0, l.find(':'));
        for (; next < required.size() && required[next].first == n; ++next) {
            ASSERT_FALSE(category.empty())
                << "models.yaml line " << n + 1 << ": required key outside a category";
            const auto sp = spans(categorySection(doc, category));
            for (const auto& id : required[next].second)
                EXPECT_TRUE(documented(sp, id))
                    << "required parameter '" << id << "' (models.yaml line " << n + 1
                    << ") is not documented in section '### `" << category << "`'";
        }
    }
}

TEST(Docs, EveryRegisteredModelIsInTheCaseReference) {
    const auto doc = reference();
    const auto all = tfsph::RegistryIndex::instance().all();
    ASSERT_FALSE(all.empty());
    for (const auto& [category, entries] : all) {
        const Section s = categorySection(doc, category);
        ASSERT_TRUE(s.found) << "registered category '" << category << "' has no section '### `"
                             << category << "`' in docs/caseReference.md";
        const auto sp = spans(s);
        for (const auto& e : entries)
            EXPECT_TRUE(documented(sp, e.name))
                << category << " model '" << e.name << "' (" << e.origin
                << ") is not documented as `" << e.name << "` in section '" << s.heading << "'";
    }
}

TEST(Docs, ModelsYamlListsExactlyTheBuiltInModels) {
    const YAML::Node models = YAML::LoadFile((kDefaults / "models.yaml").string());
    const auto all = tfsph::RegistryIndex::instance().all();
    for (const auto& cat : models) {
        const auto category = cat.first.as<std::string>();
        ASSERT_TRUE(all.count(category))
            << "models.yaml category '" << category << "' is not a registry";
        for (const auto& model : cat.second) {
            const auto name = model.first.as<std::string>();
            const auto& entries = all.at(category);
            EXPECT_TRUE(std::any_of(entries.begin(), entries.end(),
                                    [&](const auto& e) { return e.name == name; }))
                << "models.yaml has defaults for " << category << " '" << name
                << "', which is not registered";
        }
    }
    for (const auto& [category, entries] : all)
        for (const auto& e : entries)
            if (e.origin == "built-in") {
                const YAML::Node cat = models[category];
                EXPECT_TRUE(cat.IsMap() && cat[e.name].IsDefined())
                    << "built-in " << category << " model '" << e.name
                    << "' has no entry (its default parameters) in etc/defaults/models.yaml";
            }
}

/// The files of the project: `git ls-files` where the source is a git checkout, else every
/// file of the source tree outside build directories and case output.
std::vector<fs::path> projectFiles() {
    std::vector<fs::path> out;
    const std::string cmd = "git -C '" + kSource.string() + "' ls-files 2> /dev/null";
    if (FILE* p = popen(cmd.c_str(), "r")) {
        char buf[4096];
        while (fgets(buf, sizeof buf, p)) {
            std::string l(buf);
            while (!l.empty() && (l.back() == '\n' || l.back() == '\r')) l.pop_back();
            if (!l.empty()) out.push_back(kSource / l);
        }
        if (pclose(p) == 0 && !out.empty()) return out;
        out.clear();
    }
    for (auto it = fs::recursive_directory_iterator(kSource);
         it != fs::recursive_directory_iterator(); ++it) {
        const std::string name = it->path().filename().string();
        if (it->is_directory() && (startsWith(name, "build") || startsWith(name, ".") ||
                                   name == "VTK" || name == "postProcessing")) {
            it.disable_recursion_pending();
            continue;
        }
        if (it->is_regular_file()) out.push_back(it->path());
    }
    return out;
}

TEST(Docs, NoFilePointsOutsideTheProject) {
    // Spelled in pieces so that this file does not match itself.
    const std::vector<std::string> patterns = {std::string("../") + "shared",
                                               std::string("/wo") + "rk/",
                                               std::string("shared/") + "validation"};
    const auto files = projectFiles();
    ASSERT_GT(files.size(), 50u) << "the project's files were not found under " << kSource;
    for (const auto& f : files) {
        if (!fs::is_regular_file(f) || fs::file_size(f) > 4'000'000) continue;
        const auto ls = lines(readText(f));
        for (std::size_t n = 0; n < ls.size(); ++n)
            for (const auto& p : patterns)
                EXPECT_EQ(ls[n].find(p), std::string::npos)
                    << fs::relative(f, kSource).string() << ":" << n + 1 << " points outside the "
                    << "project ('" << p << "'): copy what it needs into the project (reference "
                    << "data: tests/data, with its source)";
    }
}

} // namespace
