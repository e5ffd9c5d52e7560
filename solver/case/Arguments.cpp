#include "case/Arguments.hpp"

#include <fmt/format.h>

#include <charconv>
#include <iostream>
#include <stdexcept>

namespace sluice {

Arguments::Arguments(std::string program, std::string purpose, std::vector<Option> options) :
    program_(std::move(program)), purpose_(std::move(purpose)), options_(std::move(options)) {
    options_.push_back({"help", "", "print this usage and exit"});
}

bool Arguments::parse(int argc, char** argv) {
    for (int k = 1; k < argc; ++k) {
        std::string word = argv[k];
        if (word.size() < 2 || word[0] != '-')
            throw std::invalid_argument(fmt::format("unexpected argument '{}' (see {} -help)", word, program_));
        word.erase(0, word.rfind('-') == 1 ? 2 : 1);     // accept --name too
        const Option* option = nullptr;
        for (const auto& o : options_)
            if (o.name == word) option = &o;
        if (!option) throw std::invalid_argument(fmt::format("unknown option '-{}' (see {} -help)", word, program_));
        if (option->argument.empty()) {
            values_[word] = "";
        } else {
            if (k + 1 >= argc)
                throw std::invalid_argument(fmt::format("option '-{}' needs a value: -{} {}", word, word, option->argument));
            values_[word] = argv[++k];
        }
    }
    if (has("help")) {
        std::cout << usage();
        return false;
    }
    return true;
}

std::string Arguments::get(const std::string& name, const std::string& fallback) const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
}

int Arguments::getInt(const std::string& name, int fallback) const {
    if (!has(name)) return fallback;
    const std::string text = get(name);
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < 1)
        throw std::invalid_argument(fmt::format("option '-{}' needs a positive integer, got '{}'", name, text));
    return value;
}

std::string Arguments::usage() const {
    std::string out = fmt::format("Usage: {} [OPTIONS]\n{}\n\nOptions:\n", program_, purpose_);
    for (const auto& o : options_) {
        const std::string left = o.argument.empty() ? "-" + o.name : "-" + o.name + " " + o.argument;
        out += fmt::format("  {:<22} {}\n", left, o.help);
    }
    return out;
}

} // namespace sluice
