#include "support/suite.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "gate/report.h"
#include "scenario/json_strict.h"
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

void ExpectSameHeadlineMetrics(const std::map<std::string, RunResult>& coarse,
                               const std::map<std::string, RunResult>& fine, double overshoot_pp,
                               double rmse_rel, double rmse_abs_N) {
  for (const auto& [name, rc] : coarse) {
    const auto it = fine.find(name);
    if (it == fine.end()) {
      ADD_FAILURE() << name << " has no finer run";
      continue;
    }
    const double oc = Metric(rc, "/force_true/contact/overshoot_pct");
    const double of = Metric(it->second, "/force_true/contact/overshoot_pct");
    const double ec = Metric(rc, "/force_true/tracking/rmse_N");
    const double ef = Metric(it->second, "/force_true/tracking/rmse_N");
    std::printf("%-28s overshoot %7.3f -> %7.3f %%   rmse %.5f -> %.5f N\n", name.c_str(), oc, of,
                ec, ef);
    EXPECT_NEAR(of, oc, overshoot_pp) << name;
    EXPECT_NEAR(ef, ec, rmse_rel * ec + rmse_abs_N) << name;
  }
}

int MujocoWarningCount(const RunResult& r) {
  const nlohmann::ordered_json::json_pointer p("/mujoco_warnings/count");
  return r.metrics.contains(p) ? r.metrics.at(p).get<int>() : 0;
}

gate::RunSet ToRunSet(const std::map<std::string, RunResult>& runs) {
  gate::RunSet out;
  for (const auto& [name, r] : runs)
    gate::AddRun(out, nlohmann::json::parse(r.metrics.dump()), "run " + name);
  return out;
}

std::vector<gate::ClaimRow> ExpectClaimsHold(const std::string& claims_file,
                                             const gate::RunSet& runs) {
  const std::string path = SourceDir() + "/" + claims_file;
  const gate::Claims claims = gate::ParseClaims(LoadStrictJsonFile(path), claims_file);
  gate::CheckReport report;
  report.claims_sources = {claims_file};
  report.claims = gate::EvaluateClaims(claims, runs);
  gate::PrintTable(report, stdout);
  std::fflush(stdout);
  for (const gate::ClaimRow& r : report.claims) {
    EXPECT_NE(r.verdict, gate::Verdict::kFail) << r.id << ": " << r.text << ": " << r.values;
    EXPECT_NE(r.verdict, gate::Verdict::kUnexpectedPass)
        << r.id << " holds (" << r.values << "): remove its expected_to_fail mark";
  }
  return report.claims;
}

}  // namespace fb::test
