#include "io/TimeSelection.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace sluice {

namespace {

struct Range {
    double lo, hi;
};

std::optional<double> number(const std::string& text) {
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::vector<Range> parse(const std::string& spec) {
    const auto bad = [&] {
        return std::invalid_argument(
            fmt::format("option '-time' expects times and ranges, as 0.5, 0.1:0.5 or 0,1:2; got '{}'", spec));
    };
    std::vector<Range> out;
    std::string token;
    const auto flush = [&] {
        if (token.empty()) return;
        const auto colon = token.find(':');
        constexpr double inf = std::numeric_limits<double>::infinity();
        if (colon == std::string::npos) {
            const auto v = number(token);
            if (!v) throw bad();
            out.push_back({*v, *v});
        } else {
            const std::string a = token.substr(0, colon), b = token.substr(colon + 1);
            const auto lo = a.empty() ? std::optional<double>(-inf) : number(a);
            const auto hi = b.empty() ? std::optional<double>(inf) : number(b);
            if (!lo || !hi || (a.empty() && b.empty()) || *lo > *hi) throw bad();
            out.push_back({*lo, *hi});
        }
        token.clear();
    };
    for (const char c : spec) {
        if (c == ',' || c == ' ') flush();
        else token += c;
    }
    flush();
    if (out.empty()) throw bad();
    return out;
}

} // namespace

TimeList selectTimes(const TimeList& times, const std::string& spec) {
    const auto ranges = parse(spec);
    TimeList out;
    for (const auto& entry : times) {
        const double t = entry.first;
        for (const auto& r : ranges) {
            const double tol = 1e-9 * std::max(1.0, std::abs(t));
            if (t >= r.lo - tol && t <= r.hi + tol) {
                out.push_back(entry);
                break;
            }
        }
    }
    return out;
}

} // namespace sluice
