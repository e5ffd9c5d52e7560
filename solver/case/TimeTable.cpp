#include "case/TimeTable.hpp"

#include "case/CaseError.hpp"
#include "case/Dict.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <optional>
#include <sstream>
#include <system_error>

namespace sluice {

namespace {

// The numbers of one CSV line, or nullopt when a field is not a finite number (a header line).
std::optional<std::vector<double>> numbersOf(const std::string& line) {
    std::vector<double> out;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
        const auto first = field.find_first_not_of(" \t\r"), last = field.find_last_not_of(" \t\r");
        if (first == std::string::npos) return std::nullopt;
        const std::string text = field.substr(first, last - first + 1);
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
        out.push_back(value);
    }
    return out;
}

} // namespace

TimeTable readTimeTable(std::istream& in, const std::string& file, const std::string& columns, std::size_t numbers) {
    TimeTable table;
    bool header = false;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        const auto row = numbersOf(line);
        if (!row) {
            if (table.times.empty() && !header) {   // one header line of column names may lead the rows
                header = true;
                continue;
            }
            throw CaseError(fmt::format("{}:{}: expected {} numbers ({}), got '{}'", file, number, numbers, columns, line));
        }
        if (row->size() != numbers)
            throw CaseError(fmt::format("{}:{}: expected {} numbers ({}), got {}", file, number, numbers, columns, row->size()));
        if (!table.times.empty() && !((*row)[0] > table.times.back()))
            throw CaseError(fmt::format("{}:{}: the times must increase: t = {} after t = {}", file, number, (*row)[0],
                                        table.times.back()));
        table.times.push_back((*row)[0]);
        table.rows.emplace_back(row->begin() + 1, row->end());
    }
    if (table.times.empty()) throw CaseError(fmt::format("{}: the table has no rows ({})", file, columns));
    return table;
}

TimeTable readTimeTable(const Dict& d, const std::string& key, const std::filesystem::path& caseDir,
                        const std::string& columns, std::size_t numbers) {
    const auto file = d.get<std::string>(key);
    const std::filesystem::path path = caseDir / file;
    std::ifstream in(path);
    std::error_code unreadable;
    if (!std::filesystem::is_regular_file(path, unreadable) || !in)
        d.fail(key, fmt::format("cannot read the table '{}'", file));
    return readTimeTable(in, file, columns, numbers);
}

} // namespace sluice
