// The fuzz target of the case-dictionary readers and a short deterministic fuzz pass for CI (label "fuzz").
// A long run is the standalone caseFuzzer (README: "Fuzzing the case readers").
#include "CaseFuzz.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace sluice::fuzz;

namespace {

std::string fileName(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

// The outcome of one input, with any exception other than a CaseError as the text "bug: ...".
std::string outcomeOf(const std::string& text, int target) {
    std::string message;
    try {
        switch (runOne(text, target, &message)) {
        case Outcome::accepted: return "accepted";
        case Outcome::caseError: return "CaseError: " + message;
        case Outcome::multiLineCaseError: return "multi-line CaseError: " + message;
        case Outcome::controlCharacterCaseError: return "control-character CaseError: " + message;
        }
    } catch (const std::exception& e) {
        return std::string("bug: ") + e.what();
    }
    return "bug: no outcome";
}

} // namespace

// Every tutorial's dictionaries are seeds and are accepted; the hand-written seeds of tests/fuzz/corpus are
// accepted when named ok-*, rejected with a one-line CaseError when named bad-*, and either when named edge-*.
TEST(CaseFuzz, SeedCorpus) {
    const auto corpus = loadCorpus(defaultSourceDir());
    int perTarget[targetCount] = {0, 0, 0};
    int tutorials = 0;
    for (const auto& seed : corpus) {
        if (seed.target < 0) continue;
        ++perTarget[seed.target];
        const std::string outcome = outcomeOf(seed.text, seed.target);
        const std::string name = fileName(seed.name);
        if (seed.name.find("/tutorials/") != std::string::npos) {
            ++tutorials;
            EXPECT_EQ(outcome, "accepted") << seed.name;
        } else if (name.rfind("ok-", 0) == 0) {
            EXPECT_EQ(outcome, "accepted") << seed.name;
        } else if (name.rfind("bad-", 0) == 0) {
            EXPECT_EQ(outcome.rfind("CaseError: ", 0), 0u) << seed.name << ": " << outcome;
        } else {
            EXPECT_EQ(name.rfind("edge-", 0), 0u) << seed.name << ": name a seed ok-*, bad-* or edge-*";
            EXPECT_TRUE(outcome == "accepted" || outcome.rfind("CaseError: ", 0) == 0) << seed.name << ": " << outcome;
        }
    }
    EXPECT_GE(tutorials, 3 * 4);   // four tutorials when this was written
    for (int t = 0; t < targetCount; ++t) EXPECT_GE(perTarget[t], 8) << targetName(t);
}

TEST(CaseFuzz, BadSeedMessages) {
    EXPECT_EQ(outcomeOf("endTime: 1\ndeltaT: [0.001]\nwriteInterval: 0.1\n", controlDict),
              "CaseError: system/controlDict:2: key 'deltaT': expected a number, got 'a list or dictionary'");
    EXPECT_EQ(outcomeOf("", physicalProperties), "CaseError: constant/physicalProperties:1: missing key 'dimension'");
    EXPECT_EQ(outcomeOf("interaction: { scheme: riemann, eta: [3,\n", sphSchemes).rfind(
                  "CaseError: system/sphSchemes:2: malformed YAML: ", 0),
              0u);
}

// Inputs the fuzzer found whose message had a newline, before CaseError escaped what it echoes: a value or a key
// with a newline, a block scalar, and yaml-cpp's own message for a NUL in a plain scalar (its plain scalars take
// NUL for an escape character, and the message ends with the character after it).
TEST(CaseFuzz, MessagesStayOneLine) {
    const std::pair<const char*, const char*> inputs[] = {
        {"endTime: \"a\\nb\"\n", "system/controlDict:1: key 'endTime': expected a number, got 'a\\nb'"},
        {"endTime: |\n  1\n  2\n", "system/controlDict:1: key 'endTime': expected a number, got '1\\n2\\n'"},
        {"\"a\\nb\": 1\n", "system/controlDict:1: key 'a\\nb': unknown key; valid keys: "},
        {"endTime: \"a\\rb\"\n", "system/controlDict:1: key 'endTime': expected a number, got 'a\\rb'"},
    };
    for (const auto& [text, start] : inputs) {
        const std::string outcome = outcomeOf(text, controlDict);
        EXPECT_EQ(outcome.rfind(std::string("CaseError: ") + start, 0), 0u) << outcome;
    }
    const std::string nul = outcomeOf(std::string("a: \0\n", 5), controlDict);
    EXPECT_EQ(nul.rfind("CaseError: system/controlDict:", 0), 0u) << nul;
    EXPECT_NO_THROW(fuzzOne(std::string("a: \0\n", 5), controlDict));
    EXPECT_NO_THROW(fuzzOne("\"a\\nb\": 1\n", sphSchemes));
}

// yaml-cpp 0.7 guards its recursion at a depth of 500: deeper nesting is a CaseError, not a stack overflow.
TEST(CaseFuzz, DeepNesting) {
    for (int target = 0; target < targetCount; ++target) {
        for (const auto& [open, close] : {std::pair{"[", "]"}, std::pair{"{a: ", "}"}, std::pair{"[{a: ", "}]"},
                                          std::pair{"- ", ""}, std::pair{"[", ""}, std::pair{"? ", ""}}) {
            const std::string deep = "endTime: " + nested(open, close, 10000) + "\n";
            const std::string outcome = outcomeOf(deep, target);
            EXPECT_EQ(outcome.rfind("CaseError: ", 0), 0u) << open << " x 10000: " << outcome.substr(0, 300);
            const std::string top = nested(open, close, 10000);   // the whole document nested
            EXPECT_EQ(outcomeOf(top, target).rfind("CaseError: ", 0), 0u) << open << " x 10000 at the top";
        }
        // Block mappings nested by indentation, and flow nesting just under the guard: parsed, then rejected.
        EXPECT_EQ(outcomeOf(blockNested(2000), target).rfind("CaseError: ", 0), 0u);
        EXPECT_EQ(outcomeOf("a: " + nested("[", "]", 400) + "\n", target).rfind("CaseError: ", 0), 0u);
    }
    // yaml-cpp's DeepRecursion says only "bad file" (its message for the depth guard).
    EXPECT_EQ(outcomeOf("endTime: " + nested("[", "]", 10000) + "\n", controlDict)
                  .rfind("CaseError: system/controlDict:1: malformed YAML: ", 0),
              0u);
}

// Numbers at and past the limits of double and int, in each kind of key: a CaseError or accepted, never another
// exception.
TEST(CaseFuzz, ExtremeNumbers) {
    const char* numbers[] = {"1e308", "-1e308", "1e309", "4.9e-324", "1e-400", "-0", ".nan", "nan", ".inf", "-.inf",
                             "99999999999999999999", "-99999999999999999999", "2147483648", "-2147483649",
                             "0x7fffffff", "0xffffffffffffffffff", "0o17", "1_000", "~", "''"};
    const std::string huge(5000, '9');
    for (const char* n : numbers) {
        for (const std::string& x : {std::string(n), huge}) {
            const std::string control = "startTime: " + x + "\nendTime: " + x + "\nwriteInterval: " + x +
                                        "\npurgeWrite: " + x + "\nwritePrecision: " + x + "\n";
            const std::string schemes = "interaction: { scheme: riemann, eta: " + x + " }\nsortEvery: " + x + "\n";
            const std::string physics = "dimension: " + x + "\n";
            const std::string water = "dimension: 2\ngravity: [" + x + ", " + x + "]\nfluids: { w: { rho0: " + x +
                                      ", nu: " + x + ", eos: { type: tait, c0: " + x + ", pBackground: " + x +
                                      " } } }\ndomain: { min: [0, 0], max: [" + x + ", " + x + "] }\n";
            for (const auto& [text, target] : {std::pair{control, int(controlDict)},
                                               std::pair{schemes, int(sphSchemes)},
                                               std::pair{physics, int(physicalProperties)},
                                               std::pair{water, int(physicalProperties)}}) {
                const std::string outcome = outcomeOf(text, target);
                EXPECT_TRUE(outcome == "accepted" || outcome.rfind("CaseError: ", 0) == 0)
                    << n << ": " << outcome.substr(0, 300);
            }
        }
    }
}

// The same seed gives the same run.
TEST(CaseFuzz, Deterministic) {
    const auto corpus = loadCorpus(defaultSourceDir());
    Options options;
    options.executions = 500;
    options.seed = 42;
    const Summary a = fuzz(corpus, options), b = fuzz(corpus, options);
    EXPECT_EQ(a.accepted, b.accepted);
    EXPECT_EQ(a.caseErrors, b.caseErrors);
    EXPECT_EQ(a.multiLineMessages, b.multiLineMessages);
    EXPECT_EQ(a.controlCharMessages, b.controlCharMessages);
    EXPECT_EQ(a.poolSize, b.poolSize);
    EXPECT_EQ(a.maxInputBytes, b.maxInputBytes);
}

// The CI pass: 20000 mutated inputs, no exception other than CaseError, every message one line (a hang or a
// crash ends the process).
TEST(CaseFuzz, ShortPass) {
    Options options;
    options.executions = 20000;
    options.seed = 1;
    const Summary s = fuzz(loadCorpus(defaultSourceDir()), options);
    std::string findings;
    for (const auto& f : s.findings) findings += f + "\n";
    std::printf("%s\n%s", s.line().c_str(), findings.c_str());
    EXPECT_EQ(s.bugs, 0u) << findings;
    EXPECT_EQ(s.executions, options.executions);
    EXPECT_GT(s.caseErrors, 0u);
    EXPECT_GT(s.accepted, 0u);   // not everything is broken beyond repair: the readers' checks are exercised
}
