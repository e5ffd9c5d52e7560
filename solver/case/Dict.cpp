#include "case/Dict.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace sluice {

namespace {

std::string joined(std::initializer_list<const char*> items) {
    std::string out;
    for (const char* s : items) out += (out.empty() ? "" : ", ") + std::string(s);
    return out;
}

} // namespace

Dict Dict::parse(const std::string& text, const std::string& shownName) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw CaseError(fmt::format("{}:{}: malformed YAML: {}", shownName, e.mark.line + 1, e.msg));
    }
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw CaseError(fmt::format("{}:{}: expected a dictionary of 'key: value' lines",
                                                   shownName, root.Mark().line + 1));
    return Dict(root, shownName, "");
}

Dict Dict::read(const std::filesystem::path& file, const std::string& shownName) {
    std::ifstream in(file);
    if (!in) throw CaseError(fmt::format("{}: cannot read the file", shownName));
    std::stringstream text;
    text << in.rdbuf();
    return parse(text.str(), shownName);
}

bool Dict::has(const std::string& key) const {
    return node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node Dict::value(const std::string& key) const {
    if (!has(key)) {
        if (node_.IsMap() && node_[key]) fail(key, "no value given");   // "key:" with nothing after it
        failHere(fmt::format("missing key '{}'", key));                 // failHere adds " in 'path'"
    }
    return node_[key];
}

std::size_t Dict::lineOf(const std::string& key) const {
    if (node_.IsMap())
        for (const auto& kv : node_)
            if (kv.first.Scalar() == key) return kv.first.Mark().line + 1;
    return line();
}

std::string Dict::where(const std::string& key) const {
    return fmt::format("{}:{}: key '{}'", file_, lineOf(key), keyPath(key));
}

void Dict::fail(const std::string& key, const std::string& message) const {
    throw CaseError(fmt::format("{}: {}", where(key), message));
}

void Dict::failHere(const std::string& message) const {
    const std::string inside = path_.empty() ? "" : fmt::format(" in '{}'", path_);
    throw CaseError(fmt::format("{}:{}: {}{}", file_, line(), message, inside));
}

bool Dict::isMapAt(const std::string& key) const { return has(key) && node_[key].IsMap(); }

Dict Dict::emptyAt(const std::string& key) const {
    return Dict(YAML::Node(YAML::NodeType::Map), file_, keyPath(key), lineOf(key));
}

Dict Dict::sub(const std::string& key) const {
    YAML::Node n = value(key);
    if (!n.IsMap()) fail(key, "expected a dictionary ('{ key: value, ... }')");
    return Dict(n, file_, keyPath(key));
}

Dict Dict::subOrEmpty(const std::string& key) const {
    if (!has(key)) return emptyAt(key);
    return sub(key);
}

Dict::List Dict::list(const std::string& key) const {
    YAML::Node n = value(key);
    if (!n.IsSequence()) fail(key, "expected a list of dictionaries ('- { key: value }' lines)");
    List out;
    for (std::size_t k = 0; k < n.size(); ++k) {
        const std::string path = fmt::format("{}[{}]", keyPath(key), k);
        if (!n[k].IsMap())
            throw CaseError(fmt::format("{}:{}: key '{}': expected a dictionary", file_, n[k].Mark().line + 1, path));
        out.push_back(Dict(n[k], file_, path));
    }
    return out;
}

std::vector<std::string> Dict::keys() const {
    std::vector<std::string> out;
    if (node_.IsMap())
        for (const auto& kv : node_) out.push_back(kv.first.Scalar());
    return out;
}

template <class T> T Dict::get(const std::string& key) const {
    YAML::Node n = value(key);
    T result{};
    try {
        if constexpr (std::is_same_v<T, bool>) {
            if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
        }
        result = n.as<T>();
    } catch (const YAML::Exception&) {
        const char* expected = std::is_same_v<T, bool>          ? "true or false"
                               : std::is_floating_point_v<T>    ? "a number"
                               : std::is_integral_v<T>          ? "an integer"
                                                                : "a string";
        fail(key, fmt::format("expected {}, got '{}'", expected, n.IsScalar() ? n.Scalar() : "a list or dictionary"));
    }
    // .inf and .nan are YAML numbers, but no case quantity is infinite or undefined.
    if constexpr (std::is_floating_point_v<T>)
        if (!std::isfinite(result)) fail(key, fmt::format("expected a finite number, got '{}'", n.Scalar()));
    return result;
}
template double Dict::get<double>(const std::string&) const;
template int Dict::get<int>(const std::string&) const;
template long Dict::get<long>(const std::string&) const;
template bool Dict::get<bool>(const std::string&) const;
template std::string Dict::get<std::string>(const std::string&) const;

double Dict::positive(const std::string& key) const {
    const double v = get<double>(key);
    if (!(v > 0)) fail(key, fmt::format("must be positive, got {}", v));
    return v;
}

double Dict::positiveOr(const std::string& key, double fallback) const {
    return has(key) ? positive(key) : fallback;
}

std::vector<double> Dict::numbers(const std::string& key, std::size_t count) const {
    YAML::Node n = value(key);
    std::vector<double> out;
    try {
        if (!n.IsSequence()) throw YAML::Exception(n.Mark(), "");
        for (const auto& x : n) {
            out.push_back(x.as<double>());
            if (!std::isfinite(out.back())) throw YAML::Exception(n.Mark(), "");
        }
    } catch (const YAML::Exception&) {
        fail(key, fmt::format("expected a list of {} numbers, as [{}]", count, count == 2 ? "0, 1" : "0, 1, 2"));
    }
    if (out.size() != count) fail(key, fmt::format("expected {} numbers, got {}", count, out.size()));
    return out;
}

std::vector<std::string> Dict::names(const std::string& key) const {
    YAML::Node n = value(key);
    std::vector<std::string> out;
    if (!n.IsSequence()) fail(key, "expected a list of names, as [a, b]");
    for (const auto& x : n) {
        if (!x.IsScalar()) fail(key, "expected a list of names, as [a, b]");
        out.push_back(x.Scalar());
    }
    return out;
}

std::vector<std::vector<double>> Dict::pointList(const std::string& key, std::size_t count) const {
    YAML::Node n = value(key);
    const std::string example = count == 2 ? "[[0, 1], [2, 3]]" : "[[0, 1, 2], [3, 4, 5]]";
    if (!n.IsSequence() || n.size() == 0) fail(key, fmt::format("expected a list of points, as {}", example));
    std::vector<std::vector<double>> out;
    for (const auto& point : n) {
        std::vector<double> x;
        try {
            if (!point.IsSequence()) throw YAML::Exception(point.Mark(), "");
            for (const auto& c : point) x.push_back(c.as<double>());
        } catch (const YAML::Exception&) {
            fail(key, fmt::format("expected a list of points, as {}", example));
        }
        if (x.size() != count) fail(key, fmt::format("a point has {} coordinates, expected {}", x.size(), count));
        out.push_back(x);
    }
    return out;
}

std::string Dict::choice(const std::string& key, std::initializer_list<const char*> choices) const {
    const auto v = get<std::string>(key);
    for (const char* c : choices)
        if (v == c) return v;
    fail(key, fmt::format("unknown type '{}'; valid types: {}", v, joined(choices)));
}

std::string Dict::choiceOr(const std::string& key, std::initializer_list<const char*> choices,
                           const std::string& fallback) const {
    return has(key) ? choice(key, choices) : fallback;
}

void Dict::allowOnly(std::initializer_list<const char*> validKeys) const {
    allowOnly(std::vector<std::string>(validKeys.begin(), validKeys.end()));
}

void Dict::allowOnly(const std::vector<std::string>& validKeys) const {
    for (const auto& k : keys()) {
        bool ok = false;
        for (const auto& v : validKeys) ok = ok || k == v;
        if (!ok) fail(k, fmt::format("unknown key; valid keys: {}", fmt::join(validKeys, ", ")));
    }
}

} // namespace sluice
