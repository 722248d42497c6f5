#include "plant/registry.h"

#include <stdexcept>

#include "plant/arm/arm_plant.h"
#include "plant/slider/slider_plant.h"
#include "plant/spring_plate/spring_plate.h"
#include "plant/tape/tape_workpiece.h"

namespace fb {

const std::vector<SectionType>& PlantTypes() {
  static const std::vector<SectionType> kTypes = {
      SectionOf<SliderParams>("slider",
                              "the paper's §IV reference plant: a tool on a vertical slide"),
      // src/plant/arm/arm_plant.h explains the servo and the friction map.
      SectionOf<ArmParams>("arm", "a 2-DOF planar arm pressing a roller behind a force sensor"),
  };
  return kTypes;
}

const std::vector<SectionType>& WorkpieceTypes() {
  static const std::vector<SectionType> kTypes = {
      SectionOf<SpringPlateParams>("spring_plate",
                                   "a rigid plate on the spring k_e(t) of eq. 47 (paper §IV)",
                                   CheckSpringPlate),
      // Declared next to its model in src/plant/tape/tape_params.h.
      SectionOf<TapeParams>("tape", "the steel tape of paper §V on its supports", CheckTape),
  };
  return kTypes;
}

const std::vector<PlantPair>& PlantPairs() {
  static const std::vector<PlantPair> kPairs = {
      {"slider", "spring_plate",
       [](const Scenario& s) -> std::unique_ptr<Plant> {
         return std::make_unique<SliderPlant>(
             s,
             std::make_unique<SpringPlate>(s, PlateProfile::kRestHeight, SliderPlant::kFloorZ_m));
       }},
      {"arm", "spring_plate",
       [](const Scenario& s) -> std::unique_ptr<Plant> {
         return std::make_unique<ArmPlant>(
             s, std::make_unique<SpringPlate>(s, PlateProfile::kShape, ArmPlant::kFloorZ_m));
       }},
      {"arm", "tape",
       [](const Scenario& s) -> std::unique_ptr<Plant> {
         return std::make_unique<ArmPlant>(s, std::make_unique<TapeWorkpiece>(s));
       }},
  };
  return kPairs;
}

std::unique_ptr<Plant> MakePlant(const Scenario& s) {
  for (const PlantPair& p : PlantPairs())
    if (p.plant == s.plant.type && p.workpiece == s.workpiece.type) return p.make(s);
  throw std::logic_error("no plant for the validated pair " + s.plant.type + " x " +
                         s.workpiece.type);
}

}  // namespace fb
