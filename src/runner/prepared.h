// What Prepare builds for one run (internal to the runner).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "plant/plant.h"
#include "runner/reference.h"
#include "runner/run.h"
#include "scenario/scenario.h"
#include "sensing/sensor_model.h"

namespace fb {

// The series' column names: the base columns, the controller's telemetry, the plant's extras.
std::vector<std::string> SeriesColumns(const Controller& c, const Plant& p);

class PreparedRunImpl {
 public:
  Scenario scenario;
  std::unique_ptr<Plant> plant;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<SensorModel> sensor;
  TaskReference reference;
  Tick ticks = 0;
  RunEstimate estimate;
  int substeps = 0;
  std::vector<std::string> warnings;  // MuJoCo warnings while building the plant
  bool simulated = false;
};

}  // namespace fb
