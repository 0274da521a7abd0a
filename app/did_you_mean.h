// did_you_mean.h — the known name closest to a mistyped one, for "(did you mean --voxel-size?)"
// after an unknown option or command (CLI11 2.1 suggests nothing itself).
#pragma once
#include <string>
#include <vector>

namespace bl::app {

// Edit distance: insertions, deletions, substitutions and swaps of two neighbouring characters
// ("biuld" is one from "build"), each one edit.
size_t editDistance(const std::string& a, const std::string& b);

// The name in `known` nearest to `typed`, if it is near enough to be a typo: at most a third
// of its characters (and at least one) edited. "" when none is.
std::string closestName(const std::string& typed, const std::vector<std::string>& known);

}  // namespace bl::app
