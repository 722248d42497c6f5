// One contract, every registered controller (crocoddyl's factory tests): builds from its
// declared defaults, reset is idempotent, finite in -> finite out, NaN in -> held output and a
// flagged status, and Update() allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "control/registry.h"
#include "runner/schema.h"
#include "scenario/preset_file.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Counting global allocator for the no-allocation check. GCC cannot see that the replaced
// operator new below is malloc-based, hence the pragma.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fb {
namespace {

constexpr double kT = 0.004;

class Contract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Controller> Make() const {
    const ControllerEntry* e = FindController(GetParam());
    const std::any v = e->section.bind(ParamValues::Defaults(e->section.table));
    EXPECT_EQ(e->section.check(v, SectionContext{kT, kT / 8}), "")
        << "defaults must pass their own check";
    return e->make(v, kT);
  }
  static ControlInput Input(long k) {
    ControlInput in;
    in.t_s = k * kT;
    in.f_e_N = k < 50 ? 0.0 : 25.0 + 5.0 * std::sin(0.1 * k);
    in.f_d_N = 30.0;
    in.x_d_m = 0.001 * k;
    in.z_d_m = 0.2;
    return in;
  }
};

TEST_P(Contract, ResetIsIdempotent) {
  auto c = Make();
  std::vector<double> first, second;
  for (auto* out : {&first, &second}) {
    c->Reset();
    for (long k = 0; k < 500; ++k) {
      const ControlOutput o = c->Update(Input(k));
      out->push_back(o.x_c_m);
      out->push_back(o.z_c_m);
      for (size_t i = 0; i < c->TelemetryNames().size(); ++i) out->push_back(c->Telemetry()[i]);
    }
  }
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << "at " << i;
}

TEST_P(Contract, FiniteInFiniteOut) {
  auto c = Make();
  c->Reset();
  for (long k = 0; k < 2000; ++k) {
    const ControlOutput o = c->Update(Input(k));
    ASSERT_EQ(o.status, ControlStatus::kOk);
    ASSERT_TRUE(std::isfinite(o.x_c_m) && std::isfinite(o.z_c_m)) << "tick " << k;
    for (size_t i = 0; i < c->TelemetryNames().size(); ++i)
      ASSERT_TRUE(std::isfinite(c->Telemetry()[i])) << c->TelemetryNames()[i];
  }
}

TEST_P(Contract, NanInputHoldsTheLastCommandAndFlagsIt) {
  auto c = Make();
  c->Reset();
  ControlOutput last;
  for (long k = 0; k < 100; ++k) last = c->Update(Input(k));
  for (double bad : {double(NAN), double(INFINITY)}) {
    ControlInput in = Input(100);
    in.f_e_N = bad;
    const ControlOutput o = c->Update(in);
    EXPECT_EQ(o.status, ControlStatus::kInputNotFinite);
    EXPECT_EQ(o.x_c_m, last.x_c_m);
    EXPECT_EQ(o.z_c_m, last.z_c_m);
  }
  // A NaN on the very first tick holds the reference.
  c->Reset();
  ControlInput in = Input(0);
  in.f_d_N = NAN;
  const ControlOutput o = c->Update(in);
  EXPECT_EQ(o.status, ControlStatus::kInputNotFinite);
  EXPECT_EQ(o.z_c_m, in.z_d_m);
  // And the controller recovers on good input.
  EXPECT_EQ(c->Update(Input(1)).status, ControlStatus::kOk);
}

TEST_P(Contract, UpdateAllocatesNothing) {
  auto c = Make();
  c->Reset();
  c->Update(Input(0));
  const long before = g_allocations.load();
  for (long k = 1; k < 1000; ++k) c->Update(Input(k));
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST_P(Contract, TelemetryNamesCarryUnitsOrAreDimensionless) {
  auto c = Make();
  ASSERT_FALSE(c->TelemetryNames().empty());
  for (const std::string& n : c->TelemetryNames())
    EXPECT_TRUE(n == "sigma" || n.find('_') != std::string::npos) << n;
}

std::vector<std::string> Names() {
  std::vector<std::string> n;
  for (const ControllerEntry& e : ControllerRegistry()) n.push_back(e.name());
  return n;
}

INSTANTIATE_TEST_SUITE_P(EveryController, Contract, ::testing::ValuesIn(Names()),
                         [](const auto& info) { return info.param; });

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
