#include "runner/plant_factory.h"

#include "core/errors.h"
#include "plant/arm_plant.h"
#include "plant/arm_tape.h"
#include "plant/slider_plant.h"

namespace fb {

std::unique_ptr<Plant> MakePlant(const Scenario& s) {
  if (s.plant.type == "slider" && s.workpiece.type == "spring_plate")
    return std::make_unique<SliderPlant>(s);
  if (s.plant.type == "arm" && s.workpiece.type == "spring_plate")
    return std::make_unique<ArmPlant>(s, std::make_unique<SpringPlate>(s));
  if (s.plant.type == "arm" && s.workpiece.type == "tape")
    return std::make_unique<ArmPlant>(s, std::make_unique<TapeWorkpiece>(s));
  throw InputErrorAt(
      s.source, "/workpiece/type",
      "plant \"" + s.plant.type + "\" cannot press on workpiece \"" + s.workpiece.type + "\"");
}

}  // namespace fb
