#pragma once
// A CSV file that function objects append to, one row at a time: every row is flushed as it is written, so a
// run stopped at any moment leaves whole rows, and a failed write (full disk) is an error naming the file.
#include <filesystem>
#include <fstream>
#include <string>

namespace sluice {

class CsvFile {
public:
    // Creates the directory, truncates the file and writes `header` (lines starting with '#') and `columns`.
    void open(const std::filesystem::path& file, const std::string& header, const std::string& columns);
    bool isOpen() const { return out_.is_open(); }
    // Appends one line (without its newline) and flushes it. Throws std::runtime_error naming the file.
    void row(const std::string& line);

private:
    std::filesystem::path file_;
    std::ofstream out_;
};

} // namespace sluice
