// Shell patterns (fnmatch) over run names: --only and the baselines' run selections.
#pragma once

#include <string>
#include <vector>

namespace fb {

// True when name matches one of the shell patterns; an empty list matches everything.
bool MatchesAny(const std::string& name, const std::vector<std::string>& patterns);

}  // namespace fb
