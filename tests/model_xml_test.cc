// model.xml is the model as simulated: compiled again by plain MuJoCo it equals the
// plant's model bit for bit, and the plant's own servo and workpiece code, driven on that
// compile by a run's recorded commands, reproduces the run's f_true_N exactly (tolerance 0).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "plant/mujoco/mjcf_writeback.h"
#include "plant/mujoco/mujoco_plant.h"
#include "plant/registry.h"
#include "plant/spring_plate/spring_plate.h"
#include "runner/reference.h"
#include "runner/run.h"
#include "support/suite.h"
#include "support/test_support.h"

namespace fb {
namespace {

struct Case {
  const char* file;
  std::vector<std::string> sets;
};

// One scenario per plant: the slider on its plate, the arm on the sine plate, the arm on the
// clamped tape; short, but through the approach, the contact and some tracking.
const Case kCases[] = {
    {"scenarios/paper-sim/plane.json", {"/task/duration_s=1.5"}},
    {"scenarios/arm-sim/sine.json", {"/task/duration_s=1.5"}},
    {"scenarios/paper-exp/clamped.json",
     {"/task/duration_s=1.5", "/task/tracking_start_s=1", "/metrics/settling_allowance_s=0.2"}},
};

mjModel* LoadPlain(const std::string& path) {
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  EXPECT_NE(m, nullptr) << path << ": " << err;
  return m;
}

// Drives plant with the run's recorded commands (x_c, z_c and the reference x at every tick)
// and counts the ticks whose f_true_N differs from the run's, bit for bit.
int ReplayMismatches(const Scenario& s, Plant* plant, const Series& series) {
  const TaskReference ref = TaskReferenceFrom(s.task);
  const std::size_t f = series.Index("f_true_N"), xc = series.Index("x_c_m"),
                    zc = series.Index("z_c_m"), xd = series.Index("x_d_m");
  plant->Reset();
  int mismatches = 0;
  for (std::size_t k = 0; k < series.rows(); ++k) {
    if (plant->Read().f_true_N != series.At(k, f)) ++mismatches;
    const double t = TickTime(static_cast<Tick>(k), s.period_s());
    const AdvanceResult a = plant->Advance(static_cast<Tick>(k), series.At(k, xc), series.At(k, zc),
                                           PathState{series.At(k, xd), ref.SpeedAt(t)});
    if (!a.ok) return mismatches + static_cast<int>(series.rows() - k);
  }
  return mismatches;
}

class ModelXml : public ::testing::TestWithParam<Case> {};

TEST_P(ModelXml, ReplayOnTheWrittenModelReproducesTheTrueForce) {
  const Case& c = GetParam();
  const std::vector<Scenario> all = test::Load(c.file, c.sets, {"*-dahi-exp"});
  ASSERT_EQ(all.size(), 1u);
  const Scenario& s = all[0];
  RunOptions opt;
  opt.out_dir = test::TempDir("model-xml");
  const RunResult r = RunScenario(s, opt);
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  ASSERT_GT(r.series.rows(), 300u);
  const std::string xml_path = r.dir + "/model.xml";

  // The text compiles, with nothing but MuJoCo, to the model the plant builds, bit for bit.
  std::unique_ptr<Plant> plant = MakePlant(s);
  mjModel* loaded = LoadPlain(xml_path);
  ASSERT_NE(loaded, nullptr);
  EXPECT_EQ(FirstModelDifference(plant->model(), loaded), "");
  EXPECT_EQ(plant->ModelXml(), test::ReadFile(xml_path));

  // The same plant code stepping that compile reproduces the run.
  auto* mp = dynamic_cast<MujocoPlant*>(plant.get());
  ASSERT_NE(mp, nullptr);
  mp->ReplaceModel(loaded);
  EXPECT_EQ(ReplayMismatches(s, plant.get(), r.series), 0) << s.name;
}

INSTANTIATE_TEST_SUITE_P(EachPlant, ModelXml, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return std::string(i.index == 0   ? "SliderPlane"
                                              : i.index == 1 ? "ArmSine"
                                                             : "ArmTapeClamped");
                         });

// The replay is sensitive: the slider's model with the plate's mass of models/slider.xml
// (0.5 kg) instead of the scenario's does not reproduce the run.
TEST(ModelXmlReplay, AModelWithAnotherPlateMassDoesNotReproduceTheRun) {
  const Scenario s = test::Load(kCases[0].file, kCases[0].sets, {"*-dahi-exp"})[0];
  RunOptions opt;
  opt.write = false;
  const RunResult r = RunScenario(s, opt);
  std::unique_ptr<Plant> plant = MakePlant(s);
  const std::string path = test::TempDir("model-xml-mass") + "/model.xml";
  MjcfText x(plant->ModelXml());
  ASSERT_NE(x.Attribute("inertial", "", "mass"), "");
  test::WriteFile(path, plant->ModelXml());
  mjModel* m = LoadPlain(path);
  ASSERT_NE(m, nullptr);
  const int plate = mj_name2id(m, mjOBJ_BODY, "plate");
  ASSERT_GE(plate, 0);
  EXPECT_NEAR(m->body_mass[plate], s.workpiece.As<SpringPlateParams>().plate_mass_kg, 1e-15);
  m->body_mass[plate] = 0.5;
  dynamic_cast<MujocoPlant*>(plant.get())->ReplaceModel(m);
  EXPECT_GT(ReplayMismatches(s, plant.get(), r.series), 100);
}

}  // namespace
}  // namespace fb
