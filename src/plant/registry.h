// The plant and workpiece registry: one row per plant type, per workpiece type and per pair
// that can be combined. Adding a workpiece type is one folder with its params struct and model,
// plus a row in WorkpieceTypes() and one in PlantPairs().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/section.h"
#include "plant/plant.h"
#include "scenario/scenario.h"

namespace fb {

struct PlantPair {
  std::string plant;      // /plant/type
  std::string workpiece;  // /workpiece/type
  // Builds the plant; throws InputError naming the scenario and JSON pointer.
  std::unique_ptr<Plant> (*make)(const Scenario& s);
};

const std::vector<SectionType>& PlantTypes();
const std::vector<SectionType>& WorkpieceTypes();
const std::vector<PlantPair>& PlantPairs();

// The plant the scenario names (/plant/type x /workpiece/type; the loader checked the pair).
std::unique_ptr<Plant> MakePlant(const Scenario& s);

}  // namespace fb
