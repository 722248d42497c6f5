#include "support/suite.h"

#include <stdexcept>

#include "support/mujoco_test.h"
#include "support/test_support.h"

namespace fb::test {

std::vector<Scenario> Load(const std::string& path, const std::vector<std::string>& sets,
                           const std::vector<std::string>& only) {
  std::vector<Override> o;
  for (const std::string& s : sets) o.push_back(ParseOverride(s));
  return LoadScenarioFile(SourceDir() + "/" + path, o, only);
}

std::map<std::string, RunResult> RunAll(const std::vector<Scenario>& scenarios) {
  std::map<std::string, RunResult> out;
  RunOptions opt;
  opt.write = false;
  for (const Scenario& s : scenarios) {
    out[s.name] = RunScenario(s, opt);
    ExpectNoWarnings(out[s.name]);
  }
  return out;
}

double Metric(const RunResult& r, const std::string& pointer) {
  const auto& j = r.metrics.at(nlohmann::ordered_json::json_pointer(pointer));
  if (!j.is_number()) throw std::runtime_error(r.name + pointer + " is not a number");
  return j.get<double>();
}

}  // namespace fb::test
