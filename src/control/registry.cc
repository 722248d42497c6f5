#include "control/registry.h"

#include <atomic>
#include <deque>
#include <mutex>
#include <set>
#include <shared_mutex>

#include "control/ahi.h"
#include "control/dahi.h"
#include "control/hi.h"
#include "control/pi.h"
#include "core/errors.h"

namespace fb {
namespace {

DerivedValues HiDerived(const HiParams& p, double period_s) {
  return ImpedanceDerived(p, period_s);
}

// The σ (AHI) or σ_max (DAHI) used, beside the bound.
DerivedValues AhiDerived(const AhiParams& p, double period_s) {
  DerivedValues d = ImpedanceDerived(p, period_s);
  d["sigma"] = p.sigma;
  return d;
}
DerivedValues DahiDerived(const DahiParams& p, double period_s) {
  DerivedValues d = ImpedanceDerived(p, period_s);
  d["sigma_max"] = p.sigma_max;
  return d;
}
// The integral time T_i = K_p / K_i (0 for a pure integral law).
DerivedValues PiDerived(const PiParams& p, double) {
  return {{"integral_time_s", p.ki_m_per_N_s > 0.0 ? p.kp_m_per_N / p.ki_m_per_N_s : 0.0}};
}

// The shipped rows.
std::vector<ControllerEntry> BuiltInRows() {
  return {
      ControllerRow<HiController, HiParams>("hi", "hybrid impedance, σ = 0 (paper eq. 10-11)",
                                            CheckHi, HiDerived),
      ControllerRow<AhiController, AhiParams>(
          "ahi", "adaptive hybrid impedance, constant σ (Jung/Hsia/Bonitz; paper eq. 12-13)",
          CheckAhi, AhiDerived),
      ControllerRow<DahiController, DahiParams>(
          "dahi", "dynamic adaptive hybrid impedance, σ from |Δf| and |Δf'| (paper eq. 29)",
          CheckDahi, DahiDerived),
      ControllerRow<PiController, PiParams>(
          "pi",
          "explicit PI force control around the position interface, with anti-windup (the "
          "industrial baseline; not from the paper)",
          CheckPi, PiDerived),
  };
}

// The rows in a deque (appending keeps every row where it is: FindController's pointers stay
// valid), guarded for readers during a registration.
struct Registry {
  std::shared_mutex mutex;
  std::deque<ControllerEntry> rows;
  std::atomic<std::uint64_t> generation{0};
  Registry() {
    for (ControllerEntry& e : BuiltInRows()) {
      e.origin = "built-in";
      rows.push_back(std::move(e));
    }
  }
};

Registry& TheRegistry() {
  static Registry r;
  return r;
}

}  // namespace

std::vector<ControllerEntry> ControllerRegistry() {
  Registry& r = TheRegistry();
  std::shared_lock lock(r.mutex);
  return {r.rows.begin(), r.rows.end()};
}

const ControllerEntry* FindController(const std::string& name) {
  Registry& r = TheRegistry();
  std::shared_lock lock(r.mutex);
  for (const ControllerEntry& e : r.rows)
    if (e.name() == name) return &e;
  return nullptr;
}

void RegisterControllers(std::vector<ControllerEntry> rows, const std::string& origin) {
  Registry& r = TheRegistry();
  std::unique_lock lock(r.mutex);
  std::set<std::string> fresh;
  for (ControllerEntry& e : rows) {
    const std::string& n = e.name();
    if (n.empty()) throw InputError(origin + ": a controller without a name");
    if (!e.make || !e.section.bind)
      throw InputError(origin + ": controller " + Quoted(n) + " has no factory or no binder");
    for (const ControllerEntry& have : r.rows)
      if (have.name() == n)
        throw InputError(origin + ": controller " + Quoted(n) + " is already registered (" +
                         have.origin + "); give it another name");
    if (!fresh.insert(n).second)
      throw InputError(origin + ": controller " + Quoted(n) + " is given twice");
    if (!e.derived) e.derived = [](const std::any&, double) { return DerivedValues{}; };
    e.origin = origin;
  }
  for (ControllerEntry& e : rows) r.rows.push_back(std::move(e));
  r.generation.fetch_add(1);
}

std::uint64_t ControllerRegistryGeneration() { return TheRegistry().generation.load(); }

}  // namespace fb
