#include "control/contract.h"

#include <cmath>
#include <exception>
#include <memory>
#include <sstream>

namespace fb {
namespace {

// The input sequence of every check: free air for 50 ticks, then a force oscillating about
// 25 N below an f_d of 30 N, the reference moving along x.
ControlInput Input(long k, double period_s) {
  ControlInput in;
  in.t_s = k * period_s;
  in.f_e_N = k < 50 ? 0.0 : 25.0 + 5.0 * std::sin(0.1 * k);
  in.f_d_N = 30.0;
  in.x_d_m = 0.001 * k;
  in.z_d_m = 0.2;
  return in;
}

struct Failed {
  std::string why;
};

std::unique_ptr<Controller> Make(const ControllerEntry& e, double period_s) {
  const std::any v = e.section.bind(ParamValues::Defaults(e.section.table));
  std::unique_ptr<Controller> c = e.make(v, period_s);
  if (!c) throw Failed{"the factory returned no controller"};
  return c;
}

// Outputs and telemetry of n ticks after Reset().
std::vector<double> Trace(Controller& c, long n, double period_s) {
  std::vector<double> out;
  c.Reset();
  const size_t nt = c.TelemetryNames().size();
  for (long k = 0; k < n; ++k) {
    const ControlOutput o = c.Update(Input(k, period_s));
    out.push_back(o.x_c_m);
    out.push_back(o.z_c_m);
    out.push_back(static_cast<double>(o.status));
    for (size_t i = 0; i < nt; ++i) out.push_back(c.Telemetry()[i]);
  }
  return out;
}

// "" when a and b are identical (bit for bit, NaN equal to NaN), else where they differ.
std::string FirstDifference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return "the traces differ in length";
  for (size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i]) && !(std::isnan(a[i]) && std::isnan(b[i]))) {
      std::ostringstream os;
      os.precision(17);
      os << "value " << i << " differs: " << a[i] << " vs " << b[i];
      return os.str();
    }
  return "";
}

void DefaultsPassCheck(const ControllerEntry& e, const ContractOptions& o) {
  const std::any v = e.section.bind(ParamValues::Defaults(e.section.table));
  if (!e.section.check) return;
  const std::string err = e.section.check(v, SectionContext{o.period_s, o.period_s / 8});
  if (!err.empty()) throw Failed{"the defaults fail their own check: " + err};
}

void TelemetryNames(const ControllerEntry& e, const ContractOptions& o) {
  const auto c = Make(e, o.period_s);
  const std::vector<std::string>& names = c->TelemetryNames();
  if (names.empty()) throw Failed{"no telemetry names"};
  if (c->Telemetry() == nullptr) throw Failed{"Telemetry() is null"};
  for (const std::string& n : names)
    if (n != "sigma" && n.find('_') == std::string::npos)
      throw Failed{"telemetry name \"" + n + "\" carries no unit (e.g. e_m, rate_N_per_s)"};
}

// Reset then N updates, twice, and a second instance: identical outputs.
void ResetIsIdempotent(const ControllerEntry& e, const ContractOptions& o) {
  const auto c = Make(e, o.period_s);
  const std::vector<double> first = Trace(*c, 500, o.period_s);
  std::string d = FirstDifference(first, Trace(*c, 500, o.period_s));
  if (!d.empty()) throw Failed{"after Reset(), " + d};
  const auto other = Make(e, o.period_s);
  d = FirstDifference(first, Trace(*other, 500, o.period_s));
  if (!d.empty()) throw Failed{"a second instance, " + d + " (state shared between instances?)"};
}

void FiniteInFiniteOut(const ControllerEntry& e, const ContractOptions& o) {
  const auto c = Make(e, o.period_s);
  c->Reset();
  for (long k = 0; k < 2000; ++k) {
    const ControlOutput out = c->Update(Input(k, o.period_s));
    const std::string at = " at tick " + std::to_string(k);
    if (out.status != ControlStatus::kOk) throw Failed{"status not ok" + at};
    if (!std::isfinite(out.x_c_m) || !std::isfinite(out.z_c_m))
      throw Failed{"non-finite command" + at};
    for (size_t i = 0; i < c->TelemetryNames().size(); ++i)
      if (!std::isfinite(c->Telemetry()[i]))
        throw Failed{"telemetry " + c->TelemetryNames()[i] + " non-finite" + at};
  }
}

void NonFiniteInputHolds(const ControllerEntry& e, const ContractOptions& o) {
  const auto c = Make(e, o.period_s);
  c->Reset();
  ControlOutput last;
  for (long k = 0; k < 100; ++k) last = c->Update(Input(k, o.period_s));
  for (double bad : {double(NAN), double(INFINITY)}) {
    ControlInput in = Input(100, o.period_s);
    in.f_e_N = bad;
    const ControlOutput out = c->Update(in);
    if (out.status != ControlStatus::kInputNotFinite)
      throw Failed{"a non-finite f_e is not flagged kInputNotFinite"};
    if (out.x_c_m != last.x_c_m || out.z_c_m != last.z_c_m)
      throw Failed{"a non-finite f_e does not hold the last command"};
  }
  c->Reset();
  ControlInput in = Input(0, o.period_s);
  in.f_d_N = NAN;
  const ControlOutput first = c->Update(in);
  if (first.status != ControlStatus::kInputNotFinite || first.z_c_m != in.z_d_m ||
      first.x_c_m != in.x_d_m)
    throw Failed{"a non-finite input on the first tick does not hold the reference, flagged"};
  if (c->Update(Input(1, o.period_s)).status != ControlStatus::kOk)
    throw Failed{"no recovery on good input after a non-finite one"};
}

// The sign convention (docs/design/conventions.md): with the force missing, the command moves
// below the reference, so the tool presses harder.
void TooLittleForcePressesDown(const ControllerEntry& e, const ContractOptions& o) {
  const auto c = Make(e, o.period_s);
  c->Reset();
  ControlOutput out;
  for (long k = 0; k < 50; ++k) out = c->Update(Input(k, o.period_s));  // f_e = 0, f_d = 30
  if (!(out.z_c_m < Input(49, o.period_s).z_d_m))
    throw Failed{"z_c is not below z_d after 50 ticks without force (the tool must press)"};
  if (out.x_c_m != Input(49, o.period_s).x_d_m) throw Failed{"x_c differs from x_d"};
}

void UpdateAllocatesNothing(const ControllerEntry& e, const ContractOptions& o) {
  const auto c = Make(e, o.period_s);
  c->Reset();
  c->Update(Input(0, o.period_s));
  const long before = o.allocations();
  for (long k = 1; k < 1000; ++k) c->Update(Input(k, o.period_s));
  const long n = o.allocations() - before;
  if (n != 0) throw Failed{std::to_string(n) + " heap allocations in 999 updates"};
}

using CheckFn = void (*)(const ControllerEntry&, const ContractOptions&);
struct Check {
  std::string name;
  CheckFn fn;
};
const std::vector<Check>& Checks() {
  static const std::vector<Check> kChecks = {
      {"defaults_pass_check", DefaultsPassCheck},
      {"telemetry_names", TelemetryNames},
      {"reset_is_idempotent", ResetIsIdempotent},
      {"finite_in_finite_out", FiniteInFiniteOut},
      {"non_finite_input_holds", NonFiniteInputHolds},
      {"too_little_force_presses_down", TooLittleForcePressesDown},
      {"update_allocates_nothing", UpdateAllocatesNothing},
  };
  return kChecks;
}

}  // namespace

const std::vector<std::string>& ContractCheckNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> n;
    for (const Check& c : Checks()) n.push_back(c.name);
    return n;
  }();
  return kNames;
}

ContractResult RunContractCheck(const ControllerEntry& entry, const std::string& check,
                                const ContractOptions& opt) {
  ContractResult r;
  r.check = check;
  for (const Check& c : Checks()) {
    if (c.name != check) continue;
    if (c.fn == UpdateAllocatesNothing && !opt.allocations) {
      r.passed = r.skipped = true;
      r.detail = "no allocation counter in this program";
      return r;
    }
    try {
      c.fn(entry, opt);
      r.passed = true;
    } catch (const Failed& f) {
      r.detail = f.why;
    } catch (const std::exception& ex) {
      r.detail = std::string("threw: ") + ex.what();
    } catch (...) {
      r.detail = "threw a non-standard exception";
    }
    return r;
  }
  r.detail = "no such check";
  return r;
}

std::vector<ContractResult> RunContract(const ControllerEntry& entry, const ContractOptions& opt) {
  std::vector<ContractResult> out;
  for (const std::string& n : ContractCheckNames()) out.push_back(RunContractCheck(entry, n, opt));
  return out;
}

}  // namespace fb
