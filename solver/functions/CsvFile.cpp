#include "functions/CsvFile.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <system_error>

namespace sluice {

void CsvFile::open(const std::filesystem::path& file, const std::string& header, const std::string& columns) {
    file_ = file;
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) throw std::runtime_error(fmt::format("{}: cannot create the directory: {}", file.parent_path().string(),
                                                 ec.message()));
    out_.open(file, std::ios::trunc);
    if (!out_) throw std::runtime_error(fmt::format("{}: cannot open the file for writing", file.string()));
    row(header + columns);
}

void CsvFile::row(const std::string& line) {
    out_ << line << '\n';
    out_.flush();
    if (!out_) throw std::runtime_error(fmt::format("{}: cannot write the file", file_.string()));
}

} // namespace sluice
