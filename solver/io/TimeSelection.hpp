#pragma once
// OpenFOAM's -time option: a list of times and ranges, separated by commas or spaces: "0.5", "0.1:0.5" (both ends
// included), ":0.5" (up to), "0.5:" (from), "0,0.5:1". A time is selected when it equals a listed value (to a
// relative 1e-9, the precision of time names) or lies in a range.
#include <string>
#include <utility>
#include <vector>

namespace sluice {

using TimeList = std::vector<std::pair<double, std::string>>;   // as listTimes returns them, sorted by time

// The times of `times` that `spec` selects, in time order. Throws std::invalid_argument on a malformed spec.
TimeList selectTimes(const TimeList& times, const std::string& spec);

} // namespace sluice
