#pragma once
// An error in a case file or a case that cannot run: one line, naming the file, the line and the key. Values
// echoed from a file (a bad key, a bad type name) may hold newlines or control characters; they are escaped
// here, and a very long message is cut, so that every error stays one readable line.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sluice {

class CaseError : public std::runtime_error {
public:
    explicit CaseError(const std::string& message) : std::runtime_error(oneLine(message)) {}

    static std::string oneLine(const std::string& text) {
        constexpr std::size_t longest = 600;
        std::string out;
        for (const unsigned char c : text) {
            if (out.size() >= longest) {
                out += "...";
                break;
            }
            if (c == '\n') out += "\\n";
            else if (c == '\r') out += "\\r";
            else if (c == '\t') out += "\\t";
            else if (c < 0x20 || c == 0x7f) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "\\x%02x", c);
                out += hex;
            } else {
                out += static_cast<char>(c);
            }
        }
        return out;
    }
};

} // namespace sluice
