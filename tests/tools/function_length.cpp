// function_length: lists every C++ function in the given folders whose body
// runs over a number of lines, and exits 1 when there is one.
//
// A text scan, not a parser: comments, string and character literals and
// preprocessor lines are blanked, then braces are matched. A `{` at
// namespace or class scope opens a function body when the declaration in
// front of it has a parameter list (its last token is `)`, a qualifier such
// as const or noexcept, a trailing return type, or the end of a constructor's
// initialiser list). A body's length is its lines from `{` to `}`, less the
// lines that lie wholly inside a braced initialiser (a table's rows are data,
// not code). Nested lambdas and local classes count toward their function.
//
// Usage: function_length MAX_LINES ROOT [--allow FILE:FUNCTION]... DIR...
//   DIRs are scanned below ROOT (.cpp and .h); FILE is relative to ROOT.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Comments, literals and preprocessor lines become spaces; newlines stay.
std::string blank_non_code(std::string s) {
    const std::size_t n = s.size();
    auto blank = [&](std::size_t from, std::size_t to) { // [from, to)
        for (std::size_t k = from; k < std::min(to, n); ++k)
            if (s[k] != '\n') s[k] = ' ';
    };
    auto find_or_end = [&](const std::string& what, std::size_t from) {
        const std::size_t e = s.find(what, from);
        return e == std::string::npos ? n : e;
    };
    bool line_start = true;
    for (std::size_t i = 0; i < n; ++i) {
        const char c = s[i];
        if (c == '\n') {
            line_start = true;
            continue;
        }
        std::size_t end = i; // one past what is blanked
        if (line_start && c == '#') { // a preprocessor line and its continuations
            end = i;
            while (end < n && s[end] != '\n') end += s[end] == '\\' && end + 1 < n ? 2 : 1;
        } else if (c == '/' && i + 1 < n && s[i + 1] == '/') {
            end = find_or_end("\n", i);
        } else if (c == '/' && i + 1 < n && s[i + 1] == '*') {
            end = std::min(n, find_or_end("*/", i + 2) + 2);
        } else if (c == 'R' && i + 1 < n && s[i + 1] == '"' && (i == 0 || !std::isalnum((unsigned char)s[i - 1]))) {
            const std::size_t open = find_or_end("(", i);
            end = std::min(n, find_or_end(")" + s.substr(i + 2, open - i - 2) + "\"", open) + open - i);
        } else if (c == '"' || (c == '\'' && !(i > 0 && std::isxdigit((unsigned char)s[i - 1])))) {
            end = i + 1; // (a digit separator, 1'000, opens no literal)
            while (end < n && s[end] != c && s[end] != '\n') end += s[end] == '\\' ? 2 : 1;
            end = std::min(n, end + 1);
        }
        if (!std::isspace((unsigned char)c)) line_start = false;
        if (end > i) {
            blank(i, end);
            i = end - 1;
            if (i < n && s[i] == '\n') --i; // let the loop see the newline
        }
    }
    return s;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\n");
    return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(" \t\n") - b + 1);
}

bool ends_with_word(const std::string& s, const char* word) {
    const std::string w = word;
    if (s.size() < w.size() || s.compare(s.size() - w.size(), w.size(), w) != 0) return false;
    return s.size() == w.size() || !(std::isalnum((unsigned char)s[s.size() - w.size() - 1]) ||
                                     s[s.size() - w.size() - 1] == '_');
}

bool starts_scope(const std::string& head) {
    std::istringstream words(head);
    for (std::string w; words >> w;) {
        if (w.find('(') != std::string::npos) return false;
        if (w == "namespace" || w == "class" || w == "struct" || w == "union" || w == "enum" || w == "extern")
            return true;
    }
    return false;
}

// Does the declaration `head` (the code since the last ; { or } at this
// scope) end in a function's signature, so that the `{` after it opens a body?
bool opens_function(const std::string& head) {
    const std::string h = trim(head);
    if (h.empty() || starts_scope(h) || h.find('(') == std::string::npos) return false;
    const std::size_t close = h.rfind(')');
    if (close == std::string::npos) return false;
    const std::string after = trim(h.substr(close + 1));
    if (after.empty() || after.find("->") == 0) return true;
    if (after.back() == '}' || after.back() == ')') return true; // a constructor's initialisers: `: a_{1} {`
    for (const char* q : {"const", "noexcept", "override", "final", "mutable", "volatile", "&", "&&"})
        if (ends_with_word(after, q) || after == q) return true;
    return false;
}

std::string function_name(const std::string& head) {
    std::string h = trim(head);
    std::size_t depth = 0, open = std::string::npos;
    for (std::size_t i = 0; i < h.size() && open == std::string::npos; ++i) {
        if (h[i] == '<') ++depth;
        else if (h[i] == '>' && depth) --depth;
        else if (h[i] == '(' && depth == 0 && h.compare(i > 8 ? i - 8 : 0, 8, "operator") != 0) open = i;
    }
    h = trim(h.substr(0, open));
    const std::size_t space = h.find_last_of(" \t\n*&");
    return space == std::string::npos ? h : h.substr(space + 1);
}

struct LongFunction {
    std::string name;
    int line, length;
};

// Within a function: does the `{` after `before` open an initialiser (data)
// rather than a block of statements?
bool opens_initialiser(const std::string& body, std::size_t brace) {
    std::size_t k = brace;
    while (k > 0 && std::isspace((unsigned char)body[k - 1])) --k;
    if (k == 0) return false;
    const char p = body[k - 1];
    if (p == ')' || p == ';' || p == '{' || p == '}' || p == ']' || p == ':') return false;
    const std::string before = body.substr(k > 12 ? k - 12 : 0, k > 12 ? 12 : k);
    for (const char* w : {"else", "do", "try", "mutable", "noexcept"})
        if (ends_with_word(before, w)) return false;
    return true; // after = , ( return, a type name, ...
}

// Scans the body whose `{` is at `open`; returns the index of its `}` and
// its length in lines. A line that starts inside an initialiser and holds
// nothing outside it is data and not counted.
std::size_t measure_body(const std::string& s, std::size_t open, int* length) {
    int depth = 0, init_depth = -1, lines = 0; // init_depth: depth outside the open initialiser
    bool line_has_code = false, line_starts_in_init = false;
    std::size_t i = open;
    for (; i < s.size(); ++i) {
        const char c = s[i];
        if (c == '\n') {
            if (line_has_code || !line_starts_in_init) ++lines;
            line_starts_in_init = init_depth >= 0;
            line_has_code = false;
            continue;
        }
        if (std::isspace((unsigned char)c)) continue;
        if (init_depth < 0) line_has_code = true;
        if (c == '{') {
            if (init_depth < 0 && depth > 0 && opens_initialiser(s, i)) init_depth = depth;
            ++depth;
        } else if (c == '}' && --depth == init_depth) {
            init_depth = -1;
        }
        if (depth == 0) break;
    }
    *length = lines + 1; // the closing brace's line
    return i;
}

std::vector<LongFunction> long_functions(const std::string& text, int max_lines) {
    const std::string s = blank_non_code(text);
    std::vector<LongFunction> found;
    std::vector<bool> scope_is_init; // per open brace at namespace/class scope: an initialiser
    std::string head;
    int line = 1;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if (c == '\n') ++line;
        const bool in_init = !scope_is_init.empty() && scope_is_init.back();
        if (c == '{' && !in_init && opens_function(head)) {
            int length = 0;
            const std::size_t close = measure_body(s, i, &length);
            if (length > max_lines) found.push_back({function_name(head), line, length});
            line += int(std::count(s.begin() + long(i), s.begin() + long(std::min(close, s.size())), '\n'));
            i = close;
            head.clear();
        } else if (c == '{') {
            scope_is_init.push_back(in_init || !starts_scope(head));
            if (!scope_is_init.back()) head.clear();
            else head += c;
        } else if (c == '}') {
            const bool was_init = !scope_is_init.empty() && scope_is_init.back();
            if (!scope_is_init.empty()) scope_is_init.pop_back();
            if (was_init) head += c;
            else head.clear();
        } else if (c == ';' && !in_init) {
            head.clear();
        } else {
            head += c;
        }
    }
    return found;
}

std::string read_file(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: function_length MAX_LINES ROOT [--allow FILE:FUNCTION]... DIR...\n");
        return 2;
    }
    const int max_lines = std::atoi(argv[1]);
    const fs::path root = argv[2];
    std::set<std::string> allowed;
    std::vector<fs::path> files;
    for (int a = 3; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "--allow" && a + 1 < argc) {
            allowed.insert(argv[++a]);
            continue;
        }
        for (const auto& e : fs::recursive_directory_iterator(root / arg))
            if (e.is_regular_file() && (e.path().extension() == ".cpp" || e.path().extension() == ".h"))
                files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    int over = 0, allowed_seen = 0;
    for (const fs::path& f : files) {
        const std::string rel = fs::relative(f, root).generic_string();
        for (const LongFunction& fn : long_functions(read_file(f), max_lines)) {
            const bool ok = allowed.count(rel + ":" + fn.name) > 0;
            std::printf("%s:%d: %s is %d lines%s\n", rel.c_str(), fn.line, fn.name.c_str(), fn.length,
                        ok ? " (allowed)" : "");
            (ok ? allowed_seen : over) += 1;
        }
    }
    std::printf("%zu files: %d function(s) over %d lines, %d allowed\n", files.size(), over, max_lines, allowed_seen);
    return over ? 1 : 0;
}
