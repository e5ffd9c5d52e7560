#pragma once
// An error in a case file or a case that cannot run: one line, naming the file, the line and the key.
#include <stdexcept>
#include <string>

namespace sluice {

class CaseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace sluice
