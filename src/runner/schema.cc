#include "runner/schema.h"

#include "control/registry.h"
#include "metrics/metrics_params.h"
#include "plant/registry.h"
#include "record/outputs.h"
#include "sensing/sensor_model.h"

namespace fb {

const ScenarioSchema& DefaultSchema() {
  static const ScenarioSchema kSchema = [] {
    ScenarioSchema s;
    s.plants = PlantTypes();
    s.workpieces = WorkpieceTypes();
    for (const PlantPair& p : PlantPairs()) s.pairs.emplace_back(p.plant, p.workpiece);
    for (const ControllerEntry& e : ControllerRegistry()) s.controllers.push_back(e.section);
    s.sensor = SectionOf<SensorParams>("", "");
    s.metrics = SectionOf<MetricsParams>("", "");
    s.outputs = SectionOf<OutputParams>("", "");
    return s;
  }();
  return kSchema;
}

std::vector<Scenario> LoadScenarioFile(const std::string& path,
                                       const std::vector<Override>& overrides,
                                       const std::vector<std::string>& only) {
  return LoadScenarioFile(DefaultSchema(), path, overrides, only);
}

std::vector<Scenario> LoadScenarioJson(const nlohmann::json& doc, const std::string& source,
                                       const std::vector<Override>& overrides,
                                       const std::vector<std::string>& only) {
  return LoadScenarioJson(DefaultSchema(), doc, source, overrides, only);
}

}  // namespace fb
