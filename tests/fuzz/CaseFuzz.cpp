#include "CaseFuzz.hpp"

#include "case/CaseFiles.hpp"
#include "effects/Effect.hpp"
#include "functions/FunctionObject.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cxxabi.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <typeinfo>
#include <unordered_set>

// With -fsanitize=undefined a report is only printed and the run goes on; a fuzzer must stop at the first one.
// The runtimes call these hooks when present; without sanitizers they are never called.
extern "C" const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }
extern "C" const char* __asan_default_options() { return "abort_on_error=0:detect_leaks=1"; }
// Present only when a sanitizer runtime is linked: then its reports end the run, and this saves the input first.
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace sluice::fuzz {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* targetName(int target) {
    switch (target) {
    case controlDict: return "controlDict";
    case sphSchemes: return "sphSchemes";
    case physicalProperties: return "physicalProperties";
    case decomposeParDict: return "decomposeParDict";
    default: return "none";
    }
}

const char* shownName(int target) {
    switch (target) {
    case controlDict: return "system/controlDict";
    case sphSchemes: return "system/sphSchemes";
    case physicalProperties: return "constant/physicalProperties";
    case decomposeParDict: return "system/decomposeParDict";
    default: return "none";
    }
}

Outcome runOne(const std::string& text, int target, std::string* message) {
    try {
        const Dict d = Dict::parse(text, shownName(target));
        switch (target) {
        case controlDict: {
            const ControlDict c = ControlDict::parse(d);
            // What the function objects read of their entries: their own constructors, which open no file. The
            // dimension is the case's, which this file does not say: an entry either dimension accepts is accepted.
            // So are the walls: the body an entry names is taken to be a wall of the case that moves (at rest); an
            // entry that names none sees one fixed wall (a case with walls, which `forces` for every body needs).
            for (const auto& [name, entry] : c.functions) {
                const auto check = [&, &name = name, &entry = entry](auto dimension) {
                    constexpr int D = decltype(dimension)::value;
                    CaseSetup setup;
                    setup.physics.dimension = D;
                    setup.physics.gravity[D - 1] = -9.81;
                    if (entry.has("body")) {
                        PhysicalProperties::Wall wall{entry.get<std::string>("body")};
                        wall.moving = true;
                        setup.physics.walls.push_back(wall);
                        YAML::Node motion;
                        motion["type"] = "linear";
                        for (int k = 0; k < D; ++k) motion["velocity"].push_back(0);
                        YAML::Node physics;
                        physics["walls"][wall.name]["motion"] = motion;
                        setup.physicsDict = Dict::parse(YAML::Dump(physics), "constant/physicalProperties");
                    } else {
                        setup.physics.walls.push_back(PhysicalProperties::Wall{"wall"});
                    }
                    (void)makeFunction<D>(entry, {name, "fuzz", "0", &setup});
                };
                try {
                    check(std::integral_constant<int, 2>());
                } catch (const CaseError&) {
                    check(std::integral_constant<int, 3>());
                }
            }
            break;
        }
        // The effects read their own entries as the case is set up: the schemes are fuzzed with a valid
        // physicalProperties, physicalProperties with valid schemes. No case directory: a table file is not read.
        case sphSchemes:
            CaseSetup::parse(Dict::parse("dimension: 2\nfluids: { water: { rho0: 1000, eos: { type: linear, c0: 20 } } }",
                                         "constant/physicalProperties"), d, "fuzz-no-case");
            break;
        case physicalProperties: {
            const PhysicalProperties pp =
                CaseSetup::parse(d, Dict::parse("interaction: { scheme: riemann }", "system/sphSchemes"), "fuzz-no-case").physics;
            for (const auto& fluid : pp.fluids)        // needs c0 or Umax, which the reader checked
                (void)fluid.equationOfState().pressure(fluid.rho0);
            (void)pp.referenceSpeed();
            for (const auto& w : pp.walls) (void)pp.wallIndex(w.name);
            break;
        }
        case decomposeParDict:   // as a run on two processes reads it
            (void)DecomposeParDict::parse(d, 2);
            break;
        default: throw std::invalid_argument(fmt::format("no fuzz target {}", target));
        }
        return Outcome::accepted;
    } catch (const CaseError& e) {
        const std::string what = e.what();
        if (message) *message = what;
        if (what.find('\n') != std::string::npos) return Outcome::multiLineCaseError;
        const bool control = std::any_of(what.begin(), what.end(), [](char c) {
            return (static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f;
        });
        return control ? Outcome::controlCharacterCaseError : Outcome::caseError;
    }
}

void fuzzOne(const std::string& text, int target) {
    std::string message;
    const Outcome o = runOne(text, target, &message);
    if (o == Outcome::multiLineCaseError || o == Outcome::controlCharacterCaseError)
        throw std::logic_error("a CaseError message that is not one line: " + message);
}

// ---- Corpus ----

namespace {

std::string readFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("caseFuzz: cannot read " + file.string());
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<fs::path> sortedEntries(const fs::path& dir) {
    std::vector<fs::path> out;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

fs::path defaultSourceDir() {
#ifdef SLUICE_SOURCE_DIR
    return SLUICE_SOURCE_DIR;
#else
    return ".";
#endif
}

std::vector<SeedFile> loadCorpus(const fs::path& sourceDir) {
    std::vector<SeedFile> out;
    const std::array<std::pair<const char*, int>, 5> caseFiles{{{"system/controlDict", controlDict},
                                                                {"system/sphSchemes", sphSchemes},
                                                                {"constant/physicalProperties", physicalProperties},
                                                                {"system/decomposeParDict", decomposeParDict},
                                                                {"system/particleDict", -1}}};
    for (const auto& tutorial : sortedEntries(sourceDir / "tutorials"))
        for (const auto& [file, target] : caseFiles)
            if (fs::is_regular_file(tutorial / file))
                out.push_back({target, (tutorial / file).string(), readFile(tutorial / file)});
    for (int t = 0; t < targetCount; ++t)
        for (const auto& file : sortedEntries(sourceDir / "tests/fuzz/corpus" / targetName(t)))
            if (fs::is_regular_file(file)) out.push_back({t, file.string(), readFile(file)});
    for (int t = 0; t < targetCount; ++t)
        if (std::none_of(out.begin(), out.end(), [t](const SeedFile& s) { return s.target == t; }))
            throw std::runtime_error(fmt::format("caseFuzz: no seed for {} under {}", targetName(t),
                                                 sourceDir.string()));
    return out;
}

// ---- Mutations ----

std::string nested(const std::string& open, const std::string& close, std::size_t depth) {
    std::string out;
    out.reserve(depth * (open.size() + close.size()) + 1);
    for (std::size_t k = 0; k < depth; ++k) out += open;
    out += "1";
    for (std::size_t k = 0; k < depth; ++k) out += close;
    return out;
}

std::string blockNested(std::size_t depth) {
    std::string out;
    for (std::size_t k = 0; k < depth; ++k) out += std::string(2 * k, ' ') + "a:\n";
    out += std::string(2 * depth, ' ') + "b: 1\n";
    return out;
}

namespace {

constexpr std::size_t maxInput = 2u << 20;   // inputs are cut to 2 MiB

// "\0" inserts one NUL byte.
const char* const specials[] = {"{", "}", "[", "]", ":", ",", "-", "#", "&", "*", "!", "|", ">", "'", "\"", "%",
                                "@", "`", "?", "\n", "\t", " ", "\r", "\\", ": ", "- ", "\n  ", ", ", "\0"};

const char* const extremes[] = {
    "1e308", "-1e308", "1e309", "-1e309", "1.7976931348623157e308", "4.9e-324", "1e-400", "-0", "-0.0", "0",
    "-1", "1", "nan", "NaN", ".nan", ".NaN", ".NAN", "inf", ".inf", "-.inf", "+.inf", ".Inf", "99999999999999999999",
    "-99999999999999999999", "2147483647", "2147483648", "-2147483648", "-2147483649", "4294967296",
    "9223372036854775807", "9223372036854775808", "-9223372036854775809", "0x7fffffff", "0x80000000",
    "0xffffffffffffffffff", "0o17", "017", "08", "1_000", "+1", "1.", ".5", "1e", "e5", "1e+", "--1", "0b101",
    "1,5", "1.5.5", "~", "null", "true", "false", "yes", "no", "auto", "", "''", "\"\"", "\"1e308\"", "'nan'"};

const char* const values[] = {
    "[]", "{}", "[1, 2]", "[1, 2, 3]", "[[0, 1], [2, 3]]", "[[0, 1, 2]]", "{ a: 1 }", "{ type: probes }",
    "{ type: linear, c0: 10 }", "[x, y]", "[x, y, z]", "[a, [b]]", "~", "null", "", "!!str 1", "!!int x",
    "!!float .inf", "!!map {}", "!!seq []", "!!null", "!!binary aGk=", "!<tag:yaml.org,2002:str> x", "!local x",
    "!", "!!", "&a x", "*a", "*undefined", "&a", "&a [*a]", "&a { b: *a }", "|\n  a\n  b\n", ">-\n  a\n  b\n",
    "|+\n\n", "|9\n x\n", ">\n\n  folded\n", "\"a\\nb\"", "\"\\u0000\"", "\"\\x41\\t\"", "\"\\\"", "\"\\q\"",
    "\"\\U0010FFFF\"", "\"\\uD800\"", "'it''s'", "'", "\"", "? a\n: b", "? [a]\n: b", "[a: 1]", "{a, b}",
    "{ ? a }", "- x", "[- x]", "{ a: 1, a: 2 }", "{ : 1 }", "[,]", "{,}", "[1,,2]", "true", "false", "yes", "no",
    "on", "off", "TRUE", "True", "0x10", "auto", "probes", "riemann", "weighted", "tait", "lowDissipation",
    "\"line\nbreak\"", "'line\n\n  break'", "\"a\\\nb\"", "&anchor value", "*anchor", "@x", "`x", "%x", "a: b"};

const char* const documents[] = {"---\n", "...\n", "--- |\n  x\n", "%YAML 1.2\n---\n", "%YAML 1.1\n%YAML 1.2\n---\n",
                                 "%YAML 2.0\n---\n", "%TAG ! tag:example.com,2000:\n---\n",
                                 "%TAG !e! tag:e,2000:\n--- !e!x\n", "%FOO bar\n---\n", "--- &a\n", "--- !!map\n",
                                 "---\n---\n", "a: 1\n---\nb: 2\n", "<<: *a\n", "<<: { a: 1 }\n"};

const char* const encodings[] = {"\xEF\xBB\xBF", "\xFE\xFF", "\xFF\xFE", "\x00\x00\xFE\xFF", "\xFF\xFE\x00\x00",
                                 "\xC3\x28", "\xE2\x82", "\xF0\x9F\x98\x80", "\xED\xA0\x80", "\xC0\xAF", "\xFF",
                                 "\xE2\x80\xA8", "\xC2\x85", "\xEF\xBF\xBF"};
const std::size_t encodingLength[] = {3, 2, 2, 4, 4, 2, 2, 4, 3, 2, 1, 3, 2, 3};

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isNumberChar(char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
                                   c == '+' || c == '-'; }

class Mutator {
public:
    Mutator(const std::vector<SeedFile>& corpus, std::uint64_t seed) : rng_(seed) {
        std::unordered_set<std::string> seen;
        for (const auto& f : corpus) {
            std::size_t b = 0;
            while (b < f.text.size()) {
                std::size_t e = f.text.find('\n', b);
                e = e == std::string::npos ? f.text.size() : e + 1;
                lines_.push_back(f.text.substr(b, e - b));
                b = e;
            }
            for (std::size_t k = 0; k < f.text.size();) {
                if (!std::isalpha(static_cast<unsigned char>(f.text[k]))) { ++k; continue; }
                std::size_t e = k;
                while (e < f.text.size() && isWordChar(f.text[e])) ++e;
                std::string w = f.text.substr(k, e - k);
                if (seen.insert(w).second) words_.push_back(w);
                k = e;
            }
            texts_.push_back(&f.text);
        }
        std::sort(words_.begin(), words_.end());
    }

    const std::vector<std::string>& words() const { return words_; }
    std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }
    bool oneIn(std::uint64_t n) { return below(n) == 0; }
    template <class T, std::size_t N> const T& pick(const T (&items)[N]) { return items[below(N)]; }

    std::string mutate(std::string s) {
        int count = 1;
        while (count < 8 && oneIn(2)) ++count;
        for (int k = 0; k < count; ++k) mutateOnce(s);
        if (s.size() > maxInput) s.resize(maxInput);
        return s;
    }

private:
    std::size_t position(const std::string& s) { return below(s.size() + 1); }

    // [begin, end) of a random line, its '\n' included.
    std::pair<std::size_t, std::size_t> line(const std::string& s) {
        const std::size_t at = below(s.size());
        std::size_t b = s.rfind('\n', at == 0 ? 0 : at - 1);
        b = (b == std::string::npos || at == 0) ? 0 : b + 1;
        std::size_t e = s.find('\n', at);
        e = e == std::string::npos ? s.size() : e + 1;
        return {b, e};
    }
    std::size_t lineStart(const std::string& s) { return s.empty() ? 0 : line(s).first; }

    // [begin, end) of the value after a random ':' (up to ',', '}', ']', '#' or the end of the line); the end
    // of the text when there is no ':'.
    std::pair<std::size_t, std::size_t> value(const std::string& s) {
        std::vector<std::size_t> colons;
        for (std::size_t k = 0; k < s.size() && colons.size() < 4096; ++k)
            if (s[k] == ':') colons.push_back(k);
        if (colons.empty()) return {s.size(), s.size()};
        std::size_t b = colons[below(colons.size())] + 1;
        while (b < s.size() && s[b] == ' ') ++b;
        std::size_t e = b;
        while (e < s.size() && std::strchr(",}]#\n", s[e]) == nullptr) ++e;
        while (e > b && s[e - 1] == ' ') --e;
        return {b, e};
    }

    void replaceValue(std::string& s, const std::string& with) {
        const auto [b, e] = value(s);
        s.replace(b, e - b, with);
    }

    std::string longRun() {
        static const char* const units[] = {"a", "9", " ", "[", "{", "-", "#", ":", "\t", "'", "\"", "a: ", "[1,",
                                            "{a: ", "- ", "\n", "&a ", "*a ", "\\", "\xC3\xA9"};
        const std::size_t lengths[] = {100, 1000, 4096, 65536, 300000};
        std::size_t length = lengths[below(3)];
        if (oneIn(10)) length = lengths[3];
        if (oneIn(100)) length = lengths[4];
        const std::string unit = pick(units);
        std::string out;
        out.reserve(length + unit.size());
        while (out.size() < length) out += unit;
        return out;
    }

    std::string extreme() {
        switch (below(8)) {
        case 0: return std::string(1 + below(5000), '9');
        case 1: return "0." + std::string(below(2000), '0') + "1";
        case 2: return "1e" + std::to_string(rng_());
        case 3: return "-" + std::string(1 + below(400), '1');
        case 4: return std::string(1 + below(100000), 'x');
        default: return pick(extremes);
        }
    }

    // A number token of s, or the value after a ':'.
    std::pair<std::size_t, std::size_t> numberOrValue(const std::string& s) {
        std::vector<std::size_t> starts;
        for (std::size_t k = 0; k < s.size() && starts.size() < 4096; ++k)
            if (std::isdigit(static_cast<unsigned char>(s[k])) && (k == 0 || !isNumberChar(s[k - 1])))
                starts.push_back(k);
        if (starts.empty()) return value(s);
        std::size_t b = starts[below(starts.size())];
        if (b > 0 && (s[b - 1] == '-' || s[b - 1] == '+')) --b;
        std::size_t e = b + 1;
        while (e < s.size() && isNumberChar(s[e])) ++e;
        return {b, e};
    }

    void mutateOnce(std::string& s) {
        switch (below(24)) {
        case 0:   // flip a bit
            if (!s.empty()) s[below(s.size())] ^= static_cast<char>(1u << below(8));
            break;
        case 1:   // set a byte
            if (!s.empty()) s[below(s.size())] = static_cast<char>(below(256));
            break;
        case 2: {   // insert random bytes
            std::string bytes(1 + below(8), ' ');
            for (auto& c : bytes) c = static_cast<char>(below(256));
            s.insert(position(s), bytes);
            break;
        }
        case 3:
        case 4: {   // insert YAML-significant characters
            const auto n = 1 + below(4);
            for (std::uint64_t k = 0; k < n; ++k) {
                const char* c = pick(specials);
                s.insert(position(s), c, *c ? std::strlen(c) : 1);
            }
            break;
        }
        case 5: {   // erase a range
            if (s.empty()) break;
            const std::size_t b = below(s.size());
            s.erase(b, 1 + below(oneIn(8) ? 256 : 16));
            break;
        }
        case 6: {   // duplicate a line
            if (s.empty()) break;
            const auto [b, e] = line(s);
            const std::string copy = s.substr(b, e - b);
            s.insert(lineStart(s), copy.back() == '\n' ? copy : copy + "\n");
            break;
        }
        case 7: {   // delete a line
            if (s.empty()) break;
            const auto [b, e] = line(s);
            s.erase(b, e - b);
            break;
        }
        case 8: {   // swap two lines, or shuffle them all
            std::vector<std::string> lines;
            for (std::size_t b = 0; b < s.size();) {
                std::size_t e = s.find('\n', b);
                e = e == std::string::npos ? s.size() : e + 1;
                lines.push_back(s.substr(b, e - b));
                b = e;
            }
            if (lines.size() < 2) break;
            if (!lines.back().empty() && lines.back().back() != '\n') lines.back() += '\n';
            if (oneIn(4)) {
                for (std::size_t k = lines.size() - 1; k > 0; --k) std::swap(lines[k], lines[below(k + 1)]);
            } else {
                std::swap(lines[below(lines.size())], lines[below(lines.size())]);
            }
            s.clear();
            for (const auto& l : lines) s += l;
            break;
        }
        case 9:
        case 10: {   // splice in a line of any corpus file
            std::string l = lines_[below(lines_.size())];
            if (l.empty() || l.back() != '\n') l += '\n';
            s.insert(lineStart(s), l);
            break;
        }
        case 11: {   // cross over with another corpus file
            const std::string& other = *texts_[below(texts_.size())];
            s = s.substr(0, position(s)) + other.substr(position(other));
            break;
        }
        case 12:
        case 13: {   // an extreme number
            const auto [b, e] = numberOrValue(s);
            s.replace(b, e - b, extreme());
            break;
        }
        case 14:
        case 15: {   // another word of the corpus for a word
            std::vector<std::size_t> starts;
            for (std::size_t k = 0; k < s.size() && starts.size() < 4096; ++k)
                if (std::isalpha(static_cast<unsigned char>(s[k])) && (k == 0 || !isWordChar(s[k - 1])))
                    starts.push_back(k);
            if (starts.empty() || words_.empty()) break;
            const std::size_t b = starts[below(starts.size())];
            std::size_t e = b;
            while (e < s.size() && isWordChar(s[e])) ++e;
            s.replace(b, e - b, words_[below(words_.size())]);
            break;
        }
        case 16:
        case 17:   // a value replaced by a structure, a tag, an anchor, an alias, a block scalar, ...
            replaceValue(s, pick(values));
            break;
        case 18: {   // deep nesting, closed or not
            static const std::size_t depths[] = {2, 10, 100, 498, 499, 500, 501, 1000, 10000};
            static const std::pair<const char*, const char*> kinds[] = {
                {"[", "]"}, {"{a: ", "}"}, {"[{a: ", "}]"}, {"- ", ""}, {"[", ""}, {"{", "}"}, {"&a [", "]"},
                {"!!seq [", "]"}, {"? ", ""}};
            const std::size_t depth = depths[below(std::size(depths))];
            if (oneIn(6)) {
                s.insert(lineStart(s), blockNested(std::min<std::size_t>(depth, 600)));
            } else {
                const auto& [open, close] = kinds[below(std::size(kinds))];
                std::string n = nested(open, oneIn(4) ? "" : close, depth);
                replaceValue(s, n);
            }
            break;
        }
        case 19:   // a very long run of one unit
            s.insert(oneIn(2) ? value(s).first : position(s), longRun());
            break;
        case 20: {   // an encoding mark or a broken UTF-8 sequence
            const std::size_t k = below(std::size(encodings));
            s.insert(oneIn(3) ? 0 : position(s), encodings[k], encodingLength[k]);
            break;
        }
        case 21:   // document markers, directives, merge keys
            s.insert(oneIn(2) ? 0 : lineStart(s), pick(documents));
            break;
        case 22:   // truncate
            s.resize(position(s));
            break;
        case 23: {   // indentation: more, less, or a tab
            if (s.empty()) break;
            const std::size_t b = lineStart(s);
            switch (below(3)) {
            case 0: s.insert(b, std::string(1 + below(8), ' ')); break;
            case 1: s.insert(b, "\t"); break;
            default: {
                std::size_t e = b;
                while (e < s.size() && (s[e] == ' ' || s[e] == '\t')) ++e;
                s.erase(b, std::min<std::size_t>(e - b, 1 + below(4)));
            }
            }
            break;
        }
        }
    }

    std::mt19937_64 rng_;
    std::vector<std::string> lines_;
    std::vector<std::string> words_;
    std::vector<const std::string*> texts_;
};

// The shape of an error message, for the only feedback the engine has: numbers dropped, a quoted part kept only
// when it is made of corpus words (a key path or a valid value), and of yaml-cpp's message only the part before
// any ':' (it may end with text of the input, as in "bad YAML version: 1.x"), so that random text gives no new
// shapes.
std::string shapeOf(const std::string& message, const std::unordered_set<std::string>& words) {
    std::string out;
    const std::string malformed = ": malformed YAML: ";
    const std::size_t yaml = message.find(malformed);
    if (yaml != std::string::npos) {
        const std::size_t b = yaml + malformed.size();
        return "malformed YAML: " + message.substr(b, std::min<std::size_t>(message.find(':', b) - b, 60));
    }
    for (std::size_t k = 0; k < message.size() && out.size() < 300; ++k) {
        const char c = message[k];
        if (std::isdigit(static_cast<unsigned char>(c))) {
            if (out.empty() || out.back() != '#') out += '#';
        } else if (c == '\'') {
            const std::size_t e = message.find('\'', k + 1);
            if (e == std::string::npos) { out += "'?"; break; }
            const std::string inside = message.substr(k + 1, e - k - 1);
            bool known = inside.size() < 64;
            for (std::size_t b = 0; known && b < inside.size();) {
                if (!std::isalpha(static_cast<unsigned char>(inside[b]))) {
                    known = std::strchr("0123456789.[]", inside[b]) != nullptr;
                    ++b;
                    continue;
                }
                std::size_t w = b;
                while (w < inside.size() && isWordChar(inside[w])) ++w;
                known = words.count(inside.substr(b, w - b)) > 0;
                b = w;
            }
            out += known ? "'" + inside + "'" : "'?'";
            k = e;
        } else {
            out += c;
        }
    }
    return out;
}

std::string demangled(const char* name) {
    int status = 0;
    std::unique_ptr<char, void (*)(void*)> d(abi::__cxa_demangle(name, nullptr, nullptr, &status), std::free);
    return status == 0 && d ? d.get() : name;
}

std::string escaped(const std::string& s, std::size_t max = 200) {
    std::string out;
    for (std::size_t k = 0; k < s.size() && k < max; ++k) {
        const auto c = static_cast<unsigned char>(s[k]);
        if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c < 0x20 || c == 0x7f) out += fmt::format("\\x{:02x}", c);
        else out += static_cast<char>(c);
    }
    if (s.size() > max) out += fmt::format("... ({} bytes)", s.size());
    return out;
}

void writeFile(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

// ---- Crashes: save the input of the execution that crashed ----

std::atomic<const std::string*> crashInput{nullptr};
std::atomic<int> crashTarget{0};
char crashPath[1024] = "";

void saveCrashInput() {
    const std::string* input = crashInput.load();
    if (!input || crashPath[0] == 0) return;
    const int fd = ::open(crashPath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) return;
    const char* p = input->data();
    std::size_t left = input->size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n <= 0) break;
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    ::close(fd);
    const char note[] = "\ncaseFuzz: CRASH: the input (";
    const char* target = targetName(crashTarget.load());
    [[maybe_unused]] ssize_t r = ::write(2, note, sizeof note - 1);
    r = ::write(2, target, std::strlen(target));
    r = ::write(2, ") is in ", 8);
    r = ::write(2, crashPath, std::strlen(crashPath));
    r = ::write(2, "\n", 1);
}

extern "C" void onCrashSignal(int sig) {
    saveCrashInput();
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

void installCrashHandlers() {
    static bool installed = false;
    if (installed) return;
    installed = true;
    if (__sanitizer_set_death_callback) {   // a sanitizer handles the signals and reports; save the input first
        __sanitizer_set_death_callback(saveCrashInput);
        return;
    }
    static std::vector<char> altStack(1 << 16);   // a stack overflow needs another stack for the handler
    stack_t ss{};
    ss.ss_sp = altStack.data();
    ss.ss_size = altStack.size();
    ::sigaltstack(&ss, nullptr);
    struct sigaction sa{};
    sa.sa_handler = onCrashSignal;
    sa.sa_flags = SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(sig, &sa, nullptr);
}

// ---- Hangs: a watchdog thread ----

class Watchdog {
public:
    Watchdog(double timeoutSeconds, fs::path saveDir, std::uint64_t seed) :
        timeout_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeoutSeconds))),
        saveDir_(std::move(saveDir)), seed_(seed), thread_([this] { watch(); }) {}
    ~Watchdog() {
        {
            std::lock_guard lock(mutex_);
            stop_ = true;
        }
        wake_.notify_one();
        thread_.join();
    }
    void begin(const std::string* input, int target, std::uint64_t execution) {
        std::lock_guard lock(mutex_);
        input_ = input;
        target_ = target;
        execution_ = execution;
        start_ = Clock::now();
        running_ = true;
    }
    void end() {
        std::lock_guard lock(mutex_);
        running_ = false;
    }

private:
    void watch() {
        std::unique_lock lock(mutex_);
        while (!stop_) {
            wake_.wait_for(lock, std::chrono::milliseconds(50));
            if (!running_ || Clock::now() - start_ <= timeout_) continue;
            // The main thread is inside this execution and cannot change the input while the lock is held.
            const fs::path file = saveDir_ / fmt::format("caseFuzz-hang-{}-seed{}-exec{}.yaml", targetName(target_),
                                                         seed_, execution_);
            writeFile(file, *input_);
            std::fprintf(stderr, "caseFuzz: HANG: execution %llu (%s) ran over %.3g s; the input is in %s\n",
                         static_cast<unsigned long long>(execution_), targetName(target_),
                         std::chrono::duration<double>(timeout_).count(), file.c_str());
            std::fflush(stderr);
            std::_Exit(3);
        }
    }

    Clock::duration timeout_;
    fs::path saveDir_;
    std::uint64_t seed_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false, running_ = false;
    const std::string* input_ = nullptr;
    int target_ = 0;
    std::uint64_t execution_ = 0;
    Clock::time_point start_;
    std::thread thread_;   // last: it starts once the rest is ready
};

} // namespace

std::string Summary::line() const {
    return fmt::format("caseFuzz: executions {}, seconds {:.1f}, executions/s {:.0f}, caseErrors {}, accepted {}, "
                       "multiLineMessages {}, controlCharMessages {}, bugs {}, pool {}, slowest {:.3f} s, "
                       "largest input {} bytes",
                       executions, seconds, seconds > 0 ? static_cast<double>(executions) / seconds : 0.0,
                       caseErrors, accepted, multiLineMessages, controlCharMessages, bugs, poolSize, slowestSeconds,
                       maxInputBytes);
}

Summary fuzz(const std::vector<SeedFile>& corpus, const Options& options) {
    std::array<std::vector<std::string>, targetCount> seeds, pool;
    for (const auto& f : corpus)
        if (f.target >= 0 && f.target < targetCount) seeds[static_cast<std::size_t>(f.target)].push_back(f.text);
    for (int t = 0; t < targetCount; ++t)
        if (seeds[static_cast<std::size_t>(t)].empty())
            throw std::invalid_argument(fmt::format("caseFuzz: no seed for {}", targetName(t)));
    Mutator mutator(corpus, options.seed);
    const std::unordered_set<std::string> words(mutator.words().begin(), mutator.words().end());
    std::array<std::unordered_set<std::string>, targetCount> shapes;
    constexpr std::size_t poolLimit = 1000;            // inputs per target
    constexpr std::size_t poolInputLimit = 64 << 10;   // long inputs are made afresh, not kept and grown
    std::size_t savedBugs = 0, savedMessages = 0;
    std::unordered_set<std::string> messageShapes;   // a finding for the first bad message of each shape

    Summary summary;
    std::string input, message;
    std::snprintf(crashPath, sizeof crashPath, "%s/caseFuzz-crash-seed%llu.yaml", options.saveDir.c_str(),
                  static_cast<unsigned long long>(options.seed));
    installCrashHandlers();
    crashInput.store(&input);
    Watchdog watchdog(options.timeoutSeconds, options.saveDir, options.seed);
    const auto start = Clock::now();
    for (std::uint64_t exec = 0; exec < options.executions; ++exec) {
        const auto t = static_cast<std::size_t>(mutator.below(targetCount));
        const auto& from = (pool[t].empty() || mutator.oneIn(3)) ? seeds[t] : pool[t];
        input = mutator.mutate(from[mutator.below(from.size())]);
        summary.maxInputBytes = std::max<std::uint64_t>(summary.maxInputBytes, input.size());

        std::string bug;
        Outcome outcome = Outcome::accepted;
        message.clear();
        const auto begin = Clock::now();
        crashTarget.store(static_cast<int>(t));
        watchdog.begin(&input, static_cast<int>(t), exec);
        try {
            outcome = runOne(input, static_cast<int>(t), &message);
        } catch (const std::exception& e) {
            bug = fmt::format("{}: {}", demangled(typeid(e).name()), e.what());
        } catch (...) {
            bug = "an exception of an unknown type";
        }
        watchdog.end();
        summary.slowestSeconds =
            std::max(summary.slowestSeconds, std::chrono::duration<double>(Clock::now() - begin).count());

        const auto save = [&](const char* kind) {
            const fs::path file = options.saveDir / fmt::format("caseFuzz-{}-{}-seed{}-exec{}.yaml", kind,
                                                                targetName(static_cast<int>(t)), options.seed, exec);
            writeFile(file, input);
            return file.string();
        };
        const bool multiLine = outcome == Outcome::multiLineCaseError;
        if (bug.empty() && (multiLine || outcome == Outcome::controlCharacterCaseError)) {
            ++(multiLine ? summary.multiLineMessages : summary.controlCharMessages);
            const char* what = multiLine ? "multi-line" : "control-character";
            if (savedMessages < 20 && messageShapes.insert(shapeOf(message, words)).second) {
                ++savedMessages;
                summary.findings.push_back(fmt::format("{} CaseError ({}): \"{}\"; input in {}", what,
                                                       targetName(static_cast<int>(t)), escaped(message),
                                                       save(multiLine ? "multiline" : "controlchar")));
            }
            if (options.oneLineMessages) bug = fmt::format("a {} CaseError message: {}", what, escaped(message));
        }
        if (!bug.empty()) {
            ++summary.bugs;
            if (savedBugs < 20) {
                ++savedBugs;
                summary.findings.push_back(fmt::format("BUG ({}): {}; input in {}", targetName(static_cast<int>(t)),
                                                       escaped(bug), save("bug")));
                std::fprintf(stderr, "%s\n", summary.findings.back().c_str());
            }
            continue;
        }
        if (outcome == Outcome::accepted) ++summary.accepted;
        else ++summary.caseErrors;

        const std::string shape = outcome == Outcome::accepted ? std::string("<accepted>") : shapeOf(message, words);
        if (shapes[t].insert(shape).second && input.size() <= poolInputLimit) {
            if (pool[t].size() < poolLimit) pool[t].push_back(input);
            else pool[t][mutator.below(poolLimit)] = input;
        }
        if (options.verbose && options.executions >= 10 && (exec + 1) % (options.executions / 10) == 0) {
            summary.executions = exec + 1;
            summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
            summary.poolSize = pool[0].size() + pool[1].size() + pool[2].size();
            std::fprintf(stderr, "%s\n", summary.line().c_str());
        }
    }
    crashInput.store(nullptr);
    summary.executions = options.executions;
    summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    summary.poolSize = pool[0].size() + pool[1].size() + pool[2].size();
    return summary;
}

} // namespace sluice::fuzz
