// Builds the plant a scenario names (/plant/type x /workpiece/type).
#pragma once

#include <memory>

#include "plant/plant.h"
#include "scenario/scenario.h"

namespace fb {

// Throws InputError when the combination is not available or the model cannot be loaded.
std::unique_ptr<Plant> MakePlant(const Scenario& s);

}  // namespace fb
