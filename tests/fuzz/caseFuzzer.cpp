// caseFuzzer: the mutation fuzzer of the case-dictionary readers, standalone (tests/fuzz/CaseFuzz.hpp).
//
//   caseFuzzer [-executions N] [-seed S] [-timeout SECONDS] [-save DIR] [-source DIR] [-allowMultiLine] [-verbose]
//   caseFuzzer -replay TARGET FILE...      # runs saved inputs; TARGET: controlDict, sphSchemes, physicalProperties, decomposeParDict
//
// Defaults: 1000000 executions, seed 1, timeout 1 s, save /tmp, source the tree it was built from (its tutorials/
// and tests/fuzz/corpus/ are the seeds). A CaseError message with a '\n' or a control character (a tab aside) is a
// bug; -allowMultiLine only counts such messages.
//
// Prints one summary line; exits 0 when no bug was found, 1 on a bug (an exception other than sluice::CaseError),
// 2 on a usage error, 3 on a hang (an execution over -timeout seconds, 1 by default); a crash or a sanitizer report
// ends it with the signal or the sanitizer's status. Inputs of bugs, hangs and crashes are saved under -save (/tmp).
#include "CaseFuzz.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>

using namespace sluice::fuzz;

namespace {

int usage(const char* message) {
    std::fprintf(stderr,
                 "caseFuzzer: %s\n"
                 "usage: caseFuzzer [-executions N] [-seed S] [-timeout SECONDS] [-save DIR] [-source DIR]\n"
                 "                  [-allowMultiLine] [-verbose]\n"
                 "       caseFuzzer -replay controlDict|sphSchemes|physicalProperties|decomposeParDict FILE...\n",
                 message);
    return 2;
}

bool number(const char* text, std::uint64_t& out) {
    char* end = nullptr;
    errno = 0;
    out = std::strtoull(text, &end, 10);
    return *text && *end == 0 && errno == 0 && text[0] != '-';
}

int replay(int target, char** files, int count) {
    int status = 0;
    for (int k = 0; k < count; ++k) {
        std::ifstream in(files[k], std::ios::binary);
        if (!in) {
            std::fprintf(stderr, "caseFuzzer: cannot read %s\n", files[k]);
            status = 2;
            continue;
        }
        std::stringstream text;
        text << in.rdbuf();
        std::string message;
        try {
            const Outcome o = runOne(text.str(), target, &message);
            const char* what = o == Outcome::accepted           ? "accepted"
                               : o == Outcome::caseError        ? "CaseError: "
                               : o == Outcome::multiLineCaseError ? "multi-line CaseError: "
                                                                  : "control-character CaseError: ";
            std::printf("%s: %s%s\n", files[k], what, message.c_str());
        } catch (const std::exception& e) {
            std::printf("%s: BUG: %s\n", files[k], e.what());
            status = 1;
        }
    }
    return status;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    options.executions = 1000000;
    std::filesystem::path source = defaultSourceDir();
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        const bool hasValue = k + 1 < argc;
        std::uint64_t n = 0;
        if (a == "-executions" && hasValue) {
            if (!number(argv[++k], n)) return usage("-executions needs a whole number");
            options.executions = n;
        } else if (a == "-seed" && hasValue) {
            if (!number(argv[++k], n)) return usage("-seed needs a whole number");
            options.seed = n;
        } else if (a == "-timeout" && hasValue) {
            char* end = nullptr;
            options.timeoutSeconds = std::strtod(argv[++k], &end);
            if (*end != 0 || !(options.timeoutSeconds > 0)) return usage("-timeout needs a positive number");
        } else if (a == "-save" && hasValue) {
            options.saveDir = argv[++k];
        } else if (a == "-source" && hasValue) {
            source = argv[++k];
        } else if (a == "-allowMultiLine") {
            options.oneLineMessages = false;
        } else if (a == "-verbose") {
            options.verbose = true;
        } else if (a == "-replay" && hasValue) {
            const std::string t = argv[++k];
            for (int target = 0; target < targetCount; ++target)
                if (t == targetName(target)) return replay(target, argv + k + 1, argc - k - 1);
            return usage("-replay needs a target: controlDict, sphSchemes, physicalProperties or decomposeParDict");
        } else {
            return usage(("unknown or incomplete option '" + a + "'").c_str());
        }
    }
    try {
        const auto corpus = loadCorpus(source);
        std::fprintf(stderr, "caseFuzzer: %zu seed files under %s, seed %llu, %llu executions\n", corpus.size(),
                     source.c_str(), static_cast<unsigned long long>(options.seed),
                     static_cast<unsigned long long>(options.executions));
        const Summary s = fuzz(corpus, options);
        for (const auto& f : s.findings) std::printf("%s\n", f.c_str());
        std::printf("%s, seed %llu\n", s.line().c_str(), static_cast<unsigned long long>(options.seed));
        return s.bugs == 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "caseFuzzer: %s\n", e.what());
        return 2;
    }
}
