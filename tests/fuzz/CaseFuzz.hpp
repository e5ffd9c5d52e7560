#pragma once
// Fuzzing of the case-dictionary readers (issue 6): Dict::parse and the typed readers of system/controlDict,
// system/sphSchemes, constant/physicalProperties and system/decomposeParDict, fed with mutated case files.
//
// For any input the readers must either return or throw a sluice::CaseError whose message is one line. Any other
// exception, a crash, a sanitizer report or an execution that takes longer than the watchdog's limit is a bug.
//
// The mutation engine is deterministic: a std::mt19937_64 with a fixed seed, started from the seed corpus (every
// tutorial's dictionaries and tests/fuzz/corpus/<target>/*), with no coverage feedback other than keeping inputs
// whose error message has a shape not seen before. It needs neither libFuzzer nor clang.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sluice::fuzz {

// The dictionaries fuzzed; the index is the `target` of fuzzOne.
enum Target : int { controlDict = 0, sphSchemes = 1, physicalProperties = 2, decomposeParDict = 3 };
constexpr int targetCount = 4;
const char* targetName(int target);     // "controlDict", "sphSchemes", "physicalProperties"
const char* shownName(int target);      // the name the readers report: "system/controlDict", ...

// A CaseError message must be one line: no '\n' (multiLine), and no other control character but a tab
// (controlCharacter, as '\r' or the NUL of a truncated message).
enum class Outcome { accepted, caseError, multiLineCaseError, controlCharacterCaseError };

// Parses `text` with Dict::parse under the shown name of the target's file and runs the matching typed reader.
// A CaseError is swallowed (its message, when `message` is given, is stored there); any other exception
// propagates: it is a bug.
Outcome runOne(const std::string& text, int target, std::string* message = nullptr);

// The fuzz target itself, as a libFuzzer LLVMFuzzerTestOneInput would call it: runOne, and a CaseError whose
// message is not one line (a '\n' or another control character) is thrown on as a std::logic_error.
void fuzzOne(const std::string& text, int target);

struct SeedFile {
    int target = 0;           // -1: not a target, only a donor of lines for splicing (system/particleDict)
    std::string name;         // path, for messages
    std::string text;
};

// Every tutorial's system/{controlDict,sphSchemes,particleDict} and constant/physicalProperties, and the files of
// tests/fuzz/corpus/{controlDict,sphSchemes,physicalProperties}/, under the source tree `sourceDir`.
std::vector<SeedFile> loadCorpus(const std::filesystem::path& sourceDir);
std::filesystem::path defaultSourceDir();   // the source tree this was built from

struct Options {
    std::uint64_t executions = 20000;
    std::uint64_t seed = 1;
    double timeoutSeconds = 1.0;                // per execution; beyond it the watchdog reports a hang and exits
    std::filesystem::path saveDir = "/tmp";     // where inputs of bugs, hangs and crashes are written
    bool oneLineMessages = true;                // a CaseError message with a '\n' or a control character is a bug
    bool verbose = false;                       // a progress line every 10% of the executions
};

struct Summary {
    std::uint64_t executions = 0;
    double seconds = 0;
    std::uint64_t accepted = 0;                 // inputs every check passed
    std::uint64_t caseErrors = 0;               // inputs rejected with a CaseError (multi-line ones included)
    std::uint64_t multiLineMessages = 0;        // CaseErrors whose message has a '\n'
    std::uint64_t controlCharMessages = 0;      // CaseErrors whose message has another control character (not '\t')
    std::uint64_t bugs = 0;                     // other exceptions, and messages not one line if oneLineMessages
    std::uint64_t poolSize = 0;                 // inputs kept for a new error-message shape
    std::uint64_t maxInputBytes = 0;
    double slowestSeconds = 0;                  // the slowest single execution
    std::vector<std::string> findings;          // one line each: what, target, and the file the input is in

    std::string line() const;                   // the summary line caseFuzzer prints
};

// Runs `options.executions` mutated inputs from `corpus`, with the watchdog (a hang saves the input, prints a
// line and ends the process with status 3) and, outside sanitizers, handlers that save the input of a crash.
Summary fuzz(const std::vector<SeedFile>& corpus, const Options& options);

// Mutation helpers, exposed for the tests.
std::string nested(const std::string& open, const std::string& close, std::size_t depth);   // "[[..1..]]"
std::string blockNested(std::size_t depth);                                                  // "a:\n  a:\n ..."

} // namespace sluice::fuzz
