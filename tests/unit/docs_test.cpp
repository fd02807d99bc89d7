// The docs against the program: every tunable has a row in docs/settings.md
// whose page names it, no page names a knob that does not exist, README's
// command-line block is `tribbles --help`'s, its --list-settings example
// what that prints and its key table the help panel's keys. A knob added,
// renamed or removed without its doc fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/controls.h"
#include "demo/options.h"
#include "demo/tunables.h"

using namespace tribbles;

namespace {

const std::string kSource = TRIBBLES_TEST_SOURCE;

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// README.md and every docs/*.md, by path relative to the repository.
std::map<std::string, std::string> all_docs() {
    std::map<std::string, std::string> docs{{"README.md", read_text(kSource + "/README.md")}};
    for (const auto& f : std::filesystem::directory_iterator(kSource + "/docs"))
        if (f.path().extension() == ".md") docs["docs/" + f.path().filename().string()] = read_text(f.path().string());
    return docs;
}

// True when `name` stands in `text` as a whole word (not a prefix of a longer knob).
bool names(const std::string& text, const std::string& name) {
    const std::regex word("(^|[^a-z0-9_.])" + std::regex_replace(name, std::regex("\\."), "\\.") + "($|[^a-z0-9_])");
    return std::regex_search(text, word);
}

// The section of docs/settings.md for knobs that were measured and removed:
// pages may still name them, as history; --set refuses them.
const std::string kRetiredHeading = "\n## Knobs tried and removed";

// docs/settings.md's rows: tunable -> the page it links; with `retired`, the
// rows under kRetiredHeading instead of those above it.
std::map<std::string, std::string> settings_rows(bool retired) {
    const std::string all = read_text(kSource + "/docs/settings.md");
    const std::size_t split = std::min(all.find(kRetiredHeading), all.size());
    const std::string text = retired ? all.substr(split) : all.substr(0, split);
    const std::regex row("^\\| `([a-z0-9_.]+)` \\| \\[[^\\]]*\\]\\(([a-z_]+\\.md)[^)]*\\) \\|", std::regex::multiline);
    std::map<std::string, std::string> rows;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), row); it != std::sregex_iterator(); ++it)
        rows[(*it)[1]] = (*it)[2];
    return rows;
}

// Dotted names the docs use that are not knobs: --stats and bench.json keys
// under their section, and test names.
const std::set<std::string> kNotKnobs = {
    "render.shells_drawn", "render.scored_frames", "render.high_passes_ms", "render.high_passes_gpu_ms",
    "render.gpu_timing",   "render.fill_rate",     "shadow.map_size",       "physics.bench_smoke",
    "bench.smoke"};
const std::set<std::string> kFileExtensions = {"md", "json", "png", "txt", "vert", "frag", "glsl", "h", "cpp", "sh"};

// The lines of a fenced block that follows `heading` in `text`.
std::string block_after(const std::string& text, const std::string& heading) {
    const std::size_t at = text.find(heading);
    if (at == std::string::npos) return "";
    const std::size_t open = text.find("```\n", at);
    const std::size_t close = text.find("\n```", open + 4);
    if (open == std::string::npos || close == std::string::npos) return "";
    return text.substr(open + 4, close - open - 3);
}

// The words of a key column ("W / A / S / D", "H or F1") as single keys.
std::set<std::string> key_words(const std::string& keys) {
    std::set<std::string> out;
    std::istringstream in(keys);
    for (std::string w; in >> w;)
        if (w != "/" && w != "or") out.insert(w);
    return out;
}

} // namespace

TEST(Docs, EveryTunableHasARowHere) {
    const std::map<std::string, std::string> rows = settings_rows(false);
    const Settings s;
    for (const Settings::Entry& e : s.entries()) {
        const auto row = rows.find(e.desc.name);
        if (row == rows.end()) {
            ADD_FAILURE() << e.desc.name << " has no row in docs/settings.md (and no page that explains it)";
            continue;
        }
        EXPECT_TRUE(names(read_text(kSource + "/docs/" + row->second), e.desc.name))
            << "docs/settings.md sends " << e.desc.name << " to docs/" << row->second << ", which does not name it";
    }
    for (const auto& [name, page] : rows) EXPECT_NE(s.find(name), nullptr) << "docs/settings.md lists " << name;
    EXPECT_EQ(rows.size(), s.entries().size());
}

TEST(Docs, RetiredKnobsAreGone) {
    const Settings s;
    for (const auto& [name, page] : settings_rows(true))
        EXPECT_EQ(s.find(name), nullptr) << name << " is a tunable again: move its row up in docs/settings.md";
}

TEST(Docs, EveryKnobTheDocsNameExists) {
    const Settings s;
    std::set<std::string> prefixes;
    for (const Settings::Entry& e : s.entries()) {
        const std::string name = e.desc.name;
        prefixes.insert(name.substr(0, name.find('.')));
    }
    std::string alternatives;
    for (const std::string& p : prefixes) alternatives += (alternatives.empty() ? "" : "|") + p;
    // prefix.word not inside a path (src/fur.h) and not a file (fur.md).
    const std::regex dotted("(^|[^A-Za-z0-9_./-])((" + alternatives + ")\\.([a-z_][a-z0-9_]*))(\\.[a-z]+)?");
    const std::map<std::string, std::string> retired = settings_rows(true);
    for (const auto& [path, text] : all_docs())
        for (auto it = std::sregex_iterator(text.begin(), text.end(), dotted); it != std::sregex_iterator(); ++it) {
            const std::string name = (*it)[2];
            if ((*it)[5].matched || kFileExtensions.count((*it)[4]) || kNotKnobs.count(name) || retired.count(name)) continue;
            EXPECT_NE(s.find(name), nullptr) << path << " names " << name << ", which is no tunable";
        }
}

TEST(Docs, ReadmeCommandLineIsTheHelp) {
    const std::string readme = block_after(read_text(kSource + "/README.md"), "## Command line");
    // usage_text's option lines, without their two-space indent.
    std::istringstream help(usage_text());
    std::string options, line;
    bool in_options = false;
    while (std::getline(help, line)) {
        if (line.rfind("  --", 0) == 0) in_options = true;
        if (in_options && line.empty()) break;
        if (in_options) options += line.substr(2) + "\n";
    }
    EXPECT_FALSE(options.empty());
    EXPECT_EQ(readme, options) << "README's *Command line* block should be `tribbles --help`'s options, as printed";
}

TEST(Docs, ReadmeListSettingsExampleIsWhatItPrints) {
    const std::string example = block_after(read_text(kSource + "/README.md"), "### Tunables");
    ASSERT_FALSE(example.empty());
    EXPECT_NE(Settings().describe().find(example), std::string::npos)
        << "README's --list-settings example is not what --list-settings prints:\n" << example;
}

TEST(Docs, ReadmeKeyTableIsTheHelpPanel) {
    const std::string readme = read_text(kSource + "/README.md");
    const std::regex row("^\\| ([^|]+) \\| [^|]+ \\|$", std::regex::multiline);
    const std::size_t table = readme.find("### Keys (window)");
    ASSERT_NE(table, std::string::npos);
    const std::string section = readme.substr(table, readme.find("\n#", table + 1) - table);
    std::set<std::string> in_readme, in_panel;
    for (auto it = std::sregex_iterator(section.begin(), section.end(), row); it != std::sregex_iterator(); ++it)
        if ((*it)[1] != "key" && (*it)[1] != "---") for (const std::string& k : key_words((*it)[1])) in_readme.insert(k);
    for (int i = 0; i < kKeyHelpCount; ++i)
        for (const std::string& k : key_words(kKeyHelp[i].keys)) in_panel.insert(k);
    EXPECT_EQ(in_readme, in_panel) << "README's key table and the help panel (app/controls.cpp) list other keys";
}
