// The schema of the shipped controllers, plants, workpieces and sections, and the scenario
// loaders that use it (the scenario layer itself knows none of them: scenario/schema.h).
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace fb {

// Built on first use and again after a plugin adds controllers (an earlier schema stays valid);
// safe to call from several threads.
const ScenarioSchema& DefaultSchema();

// LoadScenarioFile / LoadScenarioJson (scenario/scenario.h) with DefaultSchema().
std::vector<Scenario> LoadScenarioFile(const std::string& path,
                                       const std::vector<Override>& overrides = {},
                                       const std::vector<std::string>& only = {});
std::vector<Scenario> LoadScenarioJson(const nlohmann::json& doc, const std::string& source,
                                       const std::vector<Override>& overrides = {},
                                       const std::vector<std::string>& only = {});

}  // namespace fb
