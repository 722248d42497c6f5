// One contract, every registered controller (crocoddyl's factory tests): builds from its
// declared defaults, reset is idempotent, finite in -> finite out, NaN in -> held output and a
// flagged status, the sign convention, and Update() allocates nothing (control/contract.h).
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <tuple>
#include <vector>

#include "cli/alloc_count.h"
#include "control/contract.h"
#include "control/registry.h"
#include "core/config.h"
#include "core/errors.h"
#include "runner/schema.h"
#include "scenario/preset_file.h"

namespace fb {
namespace {

constexpr double kT = 0.004;

// The checks live in the library (control/contract.h), shared with `forcebench
// check-controller`; here each runs as its own test, counting with the program's own counter
// (cli/alloc_count.cc, compiled into this binary too).
class Contract : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(Contract, Holds) {
  const auto& [controller, check] = GetParam();
  const ControllerEntry* e = FindController(controller);
  ASSERT_NE(e, nullptr);
  ContractOptions opt;
  opt.period_s = kT;
  opt.allocations = ThreadAllocations;
  const ContractResult r = RunContractCheck(*e, check, opt);
  EXPECT_TRUE(r.passed) << controller << " " << check << ": " << r.detail;
  EXPECT_FALSE(r.skipped) << r.detail;
}

std::vector<std::string> Names() {
  std::vector<std::string> n;
  for (const ControllerEntry& e : ControllerRegistry()) n.push_back(e.name());
  return n;
}

INSTANTIATE_TEST_SUITE_P(EveryController, Contract,
                         ::testing::Combine(::testing::ValuesIn(Names()),
                                            ::testing::ValuesIn(ContractCheckNames())),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });

// The checks can fail: a controller that breaks each rule is caught by that rule.
class Broken final : public Controller {
 public:
  explicit Broken(int flaw) : flaw_(flaw) {}
  void Reset() override {
    if (flaw_ != 1) e_ = 0.0;  // flaw 1: Reset() forgets the state
  }
  ControlOutput Update(const ControlInput& in) noexcept override {
    e_ -= 1e-5;
    if (flaw_ == 2 && in.t_s > 1.0) e_ = NAN;           // flaw 2: goes non-finite
    if (flaw_ == 4) scratch_ = std::vector<double>(8);  // flaw 4: allocates every tick
    ControlOutput o;
    o.x_c_m = in.x_d_m;
    o.z_c_m = in.z_d_m + (flaw_ == 3 ? -e_ : e_);  // flaw 3: presses the wrong way
    return o;                                      // every flaw: no NaN hold
  }
  const std::vector<std::string>& TelemetryNames() const override { return names_; }
  const double* Telemetry() const override { return &e_; }

 private:
  int flaw_;
  double e_ = 0.0;
  std::vector<double> scratch_;
  std::vector<std::string> names_{"e_m"};
};

struct BrokenParams {
  int flaw = 0;
  template <class V>
  void Visit(V& v) {
    v(flaw, Integer("flaw", 0, 9, "which rule to break"));
  }
};

ControllerEntry BrokenRow(int flaw) {
  ControllerEntry e;
  e.section = SectionOf<BrokenParams>("broken", "breaks the contract");
  e.make = [flaw](const std::any&, double) { return std::make_unique<Broken>(flaw); };
  return e;
}

TEST(ContractChecks, CatchEachBrokenRule) {
  ContractOptions opt;
  opt.allocations = ThreadAllocations;
  const std::vector<std::pair<int, std::string>> cases = {
      {0, "non_finite_input_holds"},   {1, "reset_is_idempotent"},
      {2, "finite_in_finite_out"},     {3, "too_little_force_presses_down"},
      {4, "update_allocates_nothing"},
  };
  for (const auto& [flaw, check] : cases) {
    const ContractResult r = RunContractCheck(BrokenRow(flaw), check, opt);
    EXPECT_FALSE(r.passed) << "flaw " << flaw << " passes " << check;
    EXPECT_FALSE(r.detail.empty());
    std::printf("flaw %d, %s: %s\n", flaw, check.c_str(), r.detail.c_str());
  }
  // A factory that throws fails the check, naming the exception.
  ControllerEntry throws = BrokenRow(0);
  throws.make = [](const std::any&, double) -> std::unique_ptr<Controller> {
    throw std::runtime_error("no hardware");
  };
  const ContractResult r = RunContractCheck(throws, "reset_is_idempotent", opt);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.detail, "threw: no hardware");
  // Without a counter the allocation check is skipped, not passed silently.
  EXPECT_TRUE(RunContractCheck(BrokenRow(4), "update_allocates_nothing", {}).skipped);
}

// Rows added at run time: found by name, listed after the built-in ones, never twice.
TEST(Registry, RegistersRowsAtRunTimeAndRefusesDuplicates) {
  const std::uint64_t gen = ControllerRegistryGeneration();
  ControllerEntry a = BrokenRow(0);
  a.section.name = "test-extra-a";
  RegisterControllers({a}, "/tmp/a.so");
  EXPECT_EQ(ControllerRegistryGeneration(), gen + 1);
  const ControllerEntry* found = FindController("test-extra-a");
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->origin, "/tmp/a.so");
  EXPECT_TRUE(found->derived) << "a row without derived values gets an empty one";
  EXPECT_EQ(FindController("hi")->origin, "built-in");
  EXPECT_EQ(ControllerRegistry().back().name(), "test-extra-a");
  try {
    ControllerEntry hi = BrokenRow(0);
    hi.section.name = "hi";
    RegisterControllers({hi}, "/tmp/b.so");
    FAIL() << "a duplicate name was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "/tmp/b.so: controller \"hi\" is already registered (built-in); give it "
                 "another name");
  }
  ControllerEntry b = BrokenRow(0), c = BrokenRow(0);
  b.section.name = c.section.name = "test-extra-b";
  EXPECT_THROW(RegisterControllers({b, c}, "/tmp/c.so"), InputError);
  EXPECT_EQ(FindController("test-extra-b"), nullptr) << "all or none";
  EXPECT_EQ(ControllerRegistryGeneration(), gen + 1);
  // The pointer handed out stays valid while many rows are added from another thread.
  std::thread writer([] {
    for (int i = 0; i < 200; ++i) {
      ControllerEntry r = BrokenRow(0);
      r.section.name = "test-many-" + std::to_string(i);
      RegisterControllers({r}, "thread");
    }
  });
  long seen = 0;
  for (int i = 0; i < 2000; ++i) seen += FindController("hi") != nullptr;
  writer.join();
  EXPECT_EQ(seen, 2000);
  EXPECT_EQ(found, FindController("test-extra-a"));
  EXPECT_EQ(found->name(), "test-extra-a");
  EXPECT_NE(FindController("test-many-199"), nullptr);
}

TEST(Registry, PresetsNameRealParametersAndPassChecks) {
  for (const Preset& p : ListPresets(DefaultSchema().controllers).presets) {
    const ControllerEntry* e = FindController(p.controller);
    ASSERT_NE(e, nullptr) << p.controller;
    const ParamTable& table = e->section.table;
    ParamValues v = ParamValues::Defaults(table);
    if (!p.mode.empty()) v.SetChoice("mode", p.mode);
    for (const PresetValue& pv : p.values) {
      const ParamSpec* spec = FindParam(table, pv.name);
      ASSERT_NE(spec, nullptr) << p.name << ": " << pv.name;
      if (pv.choice.empty()) {
        EXPECT_TRUE(spec->InRange(pv.number)) << p.name << ": " << pv.name;
        v.SetNum(pv.name, pv.number);
      }
    }
    EXPECT_EQ(e->section.check(e->section.bind(v), SectionContext{kT, kT / 8}), "")
        << p.name << " for " << p.controller;
    EXPECT_FALSE(p.rationale.empty());
  }
}

}  // namespace
}  // namespace fb
