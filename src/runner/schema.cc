#include "runner/schema.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>

#include "control/registry.h"
#include "metrics/metrics_params.h"
#include "plant/registry.h"
#include "record/outputs.h"
#include "sensing/sensor_model.h"

namespace fb {

namespace {

ScenarioSchema BuildSchema() {
  ScenarioSchema s;
  s.plants = PlantTypes();
  s.workpieces = WorkpieceTypes();
  for (const PlantPair& p : PlantPairs()) s.pairs.emplace_back(p.plant, p.workpiece);
  for (const ControllerEntry& e : ControllerRegistry()) s.controllers.push_back(e.section);
  s.sensor = SectionOf<SensorParams>("", "");
  s.metrics = SectionOf<MetricsParams>("", "");
  s.outputs = SectionOf<OutputParams>("", "");
  return s;
}

}  // namespace

const ScenarioSchema& DefaultSchema() {
  // Rebuilt when a plugin has added controllers; a schema handed out is kept (never freed), so
  // a reference taken before a plugin load stays valid.
  static std::mutex mutex;
  static std::vector<std::unique_ptr<const ScenarioSchema>> built;
  static std::atomic<const ScenarioSchema*> current{nullptr};
  static std::atomic<std::uint64_t> generation{~std::uint64_t{0}};
  const std::uint64_t now = ControllerRegistryGeneration();
  if (generation.load(std::memory_order_acquire) == now) return *current.load();
  std::lock_guard lock(mutex);
  if (generation.load() != now) {
    built.push_back(std::make_unique<const ScenarioSchema>(BuildSchema()));
    current.store(built.back().get());
    generation.store(now, std::memory_order_release);
  }
  return *current.load();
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
