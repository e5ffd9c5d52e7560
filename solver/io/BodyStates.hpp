#pragma once
// <time>/bodies (YAML): the floating bodies' states of a written time, one map per body, every number written so
// that it reads back to the same double (a restart goes on bit-for-bit). Absent when the case has no floating body.
#include "core/RigidBody.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sluice {

std::string bodyStatesText(const std::string& timeName, const std::vector<RigidBodyState>& bodies);
// Reads `file`; a malformed entry is a CaseError naming the file, the line and the key.
std::vector<RigidBodyState> readBodyStates(const std::filesystem::path& file);

} // namespace sluice
