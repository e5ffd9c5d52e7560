#pragma once
// A YAML dictionary of a case file. Every read names the file, line and key path when it fails, so that a user
// sees "system/sphSchemes:4: key 'kernel.type': unknown type 'wendland'; valid types: wendlandC2, cubicSpline".
#include "case/CaseError.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace sluice {

class Dict {
public:
    // Reads a file; a missing, unreadable or malformed file is a CaseError naming it (and the line).
    static Dict read(const std::filesystem::path& file, const std::string& shownName);
    static Dict parse(const std::string& text, const std::string& shownName);

    bool has(const std::string& key) const;
    Dict sub(const std::string& key) const;                 // required sub-dictionary (a map)
    Dict subOrEmpty(const std::string& key) const;          // an absent key reads as an empty map
    bool isMapAt(const std::string& key) const;             // the key is present and holds a dictionary
    Dict emptyAt(const std::string& key) const;             // an empty dictionary that errors place at the key
    std::vector<std::string> keys() const;                  // the keys of a map, in file order
    using List = std::vector<Dict>;
    List list(const std::string& key) const;                // a list of dictionaries, as "- { ... }" lines

    template <class T> T get(const std::string& key) const;
    template <class T> T getOr(const std::string& key, const T& fallback) const {
        return has(key) ? get<T>(key) : fallback;
    }
    double positive(const std::string& key) const;          // a number > 0
    double positiveOr(const std::string& key, double fallback) const;
    std::vector<double> numbers(const std::string& key, std::size_t count) const;
    std::vector<std::string> names(const std::string& key) const;   // a list of names, as [x, y]
    // A list of points of `count` coordinates each, as [[0, 1], [2, 3]].
    std::vector<std::vector<double>> pointList(const std::string& key, std::size_t count) const;
    // A string that must be one of the given choices.
    std::string choice(const std::string& key, std::initializer_list<const char*> choices) const;
    std::string choiceOr(const std::string& key, std::initializer_list<const char*> choices,
                         const std::string& fallback) const;

    // Every key present must be one of these; otherwise names the first unknown one and the valid ones.
    void allowOnly(std::initializer_list<const char*> validKeys) const;
    void allowOnly(const std::vector<std::string>& validKeys) const;

    [[noreturn]] void fail(const std::string& key, const std::string& message) const;
    [[noreturn]] void failHere(const std::string& message) const;   // about this dictionary itself
    std::string where(const std::string& key) const;        // "file:line: key 'path'"

    const std::string& file() const { return file_; }
    bool isMap() const { return node_.IsMap(); }
    std::size_t lineOf(const std::string& key) const;

private:
    Dict(YAML::Node node, std::string file, std::string path, std::size_t line = 1) :
        node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), fallbackLine_(line) {}
    std::size_t line() const { return node_.Mark().line >= 0 ? static_cast<std::size_t>(node_.Mark().line) + 1 : fallbackLine_; }
    std::string keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
    YAML::Node value(const std::string& key) const;

    YAML::Node node_;
    std::string file_;
    std::string path_;
    std::size_t fallbackLine_;   // the line errors name for a dictionary made here, which has no place in the file
};

} // namespace sluice
