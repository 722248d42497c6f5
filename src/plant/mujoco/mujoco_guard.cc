#include "plant/mujoco/mujoco_guard.h"

#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>

namespace fb {
namespace {

thread_local std::jmp_buf* g_jump = nullptr;
thread_local char g_error[1024];
thread_local std::vector<std::string> g_warnings;

extern "C" void ErrorHandler(const char* msg) {
  std::snprintf(g_error, sizeof(g_error), "%s", msg);
  if (g_jump) std::longjmp(*g_jump, 1);
  // An error outside a guarded call: nothing to return to; fail loudly instead of reading stdin.
  std::fprintf(stderr, "forcebench: MuJoCo error outside a guarded call: %s\n", msg);
  std::abort();
}

extern "C" void WarningHandler(const char* msg) {
  if (g_warnings.size() < 1000) g_warnings.emplace_back(msg);
}

const int kDivergenceWarnings[] = {mjWARN_INERTIA, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL,
                                   mjWARN_BADQPOS, mjWARN_BADQVEL,     mjWARN_BADQACC,
                                   mjWARN_BADCTRL};
const char* const kDivergenceNames[] = {"mjWARN_INERTIA", "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL",
                                        "mjWARN_BADQPOS", "mjWARN_BADQVEL",     "mjWARN_BADQACC",
                                        "mjWARN_BADCTRL"};

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ErrorHandler;
    mju_user_warning = WarningHandler;
  });
}

namespace detail {

// The guarded region holds no object with a destructor (fn is a trampoline into a callable
// that only calls MuJoCo), so longjmp out of it is well defined. Guards nest: an inner one
// restores the outer jump target when it returns either way.
bool RunGuarded(void (*fn)(void*), void* arg, std::string* error) {
  InstallMujocoHandlers();
  std::jmp_buf here;
  std::jmp_buf* outer = g_jump;
  g_jump = &here;
  if (setjmp(here) != 0) {
    g_jump = outer;
    if (error) *error = g_error;
    return false;
  }
  fn(arg);
  g_jump = outer;
  return true;
}

}  // namespace detail

bool GuardedStep(const mjModel* m, mjData* d, std::string* error) {
  return TryMujoco([m, d] { mj_step(m, d); }, error);
}

bool StepReusesForward(const mjModel* m) {
  return m->opt.integrator != mjINT_IMPLICIT && (m->opt.enableflags & mjENBL_FWDINV) == 0;
}

bool GuardedStepFrom(const mjModel* m, mjData* d, int valid, std::string* error) {
  if (!StepReusesForward(m)) return GuardedStep(m, d, error);
  return TryMujoco(
      [m, d, valid] {
        // mj_step's pipeline (engine_forward.c): check, forward, check, integrate.
        const int resets = d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number;
        mj_checkPos(m, d);
        mj_checkVel(m, d);
        const bool reset =
            d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number != resets;
        // valid = mjSTAGE_ACC: d holds this step's whole forward pass (mj_forwardSkip would
        // still run the acceleration stage and the constraint solver).
        if (reset || valid < mjSTAGE_ACC)
          mj_forwardSkip(m, d, reset ? mjSTAGE_NONE : valid, /*skipsensor=*/1);
        mj_checkAcc(m, d);
        if (m->opt.integrator == mjINT_RK4)
          mj_RungeKutta(m, d, 4);
        else
          mj_Euler(m, d);
      },
      error);
}

bool GuardedForward(const mjModel* m, mjData* d, std::string* error) {
  return TryMujoco([m, d] { mj_forward(m, d); }, error);
}

mjData* MakeData(const mjModel* m, const std::string& model_name) {
  mjData* d = nullptr;
  CallMujoco(model_name + ": mj_makeData", [m, &d] { d = mj_makeData(m); });
  if (!d) throw MujocoError(model_name + ": mj_makeData: MuJoCo could not allocate the data");
  return d;
}

void SetConst(mjModel* m, mjData* d, const std::string& model_name) {
  CallMujoco(model_name + ": mj_setConst", [m, d] { mj_setConst(m, d); });
}

void ResetData(const mjModel* m, mjData* d, const std::string& model_name) {
  CallMujoco(model_name + ": mj_resetData", [m, d] { mj_resetData(m, d); });
}

std::vector<std::string> TakeMujocoWarnings() {
  std::vector<std::string> out;
  out.swap(g_warnings);
  return out;
}

int DivergenceWarningCount(const mjData* d) {
  int n = 0;
  for (int w : kDivergenceWarnings) n += d->warning[w].number;
  return n;
}

std::string FirstDivergenceWarning(const mjData* d) {
  for (size_t i = 0; i < sizeof(kDivergenceWarnings) / sizeof(int); ++i)
    if (d->warning[kDivergenceWarnings[i]].number > 0) return kDivergenceNames[i];
  return "";
}

namespace {

// MuJoCo's multi-line message on one line: runs of whitespace become one space.
std::string OneLineMessage(const char* text) {
  std::string out;
  for (const char* p = text; *p; ++p) {
    const bool space = std::isspace(static_cast<unsigned char>(*p));
    if (!space)
      out += *p;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace

namespace {

// Models compiled in this process, by name and text (a model is compiled from its text alone,
// through a private VFS): a sweep's tasks, a benchmark's rounds and the plant's write-back check
// of a model seen before take a copy instead of compiling again.
struct CompiledModel {
  std::string key;
  std::shared_ptr<const mjModel> model;
};
constexpr std::size_t kCompileCacheSize = 8;
std::mutex g_compile_mutex;
std::deque<CompiledModel> g_compiled;

std::string CompileKey(const std::string& xml, const std::string& name) {
  return name + '\0' + xml;
}

mjModel* CopyCompiled(const std::string& key, const std::string& who) {
  std::shared_ptr<const mjModel> hit;
  {
    std::lock_guard<std::mutex> lock(g_compile_mutex);
    for (const CompiledModel& c : g_compiled)
      if (c.key == key) hit = c.model;
  }
  if (!hit) return nullptr;
  mjModel* m = nullptr;
  const mjModel* from = hit.get();
  CallMujoco(who + ": mj_copyModel", [from, &m] { m = mj_copyModel(nullptr, from); });
  return m;
}

void KeepCompiled(std::string key, const mjModel* m, const std::string& who) {
  mjModel* copy = nullptr;
  CallMujoco(who + ": mj_copyModel", [m, &copy] { copy = mj_copyModel(nullptr, m); });
  std::shared_ptr<const mjModel> kept(
      copy, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
  std::lock_guard<std::mutex> lock(g_compile_mutex);
  if (g_compiled.size() >= kCompileCacheSize) g_compiled.pop_front();
  g_compiled.push_back({std::move(key), std::move(kept)});
}

}  // namespace

mjModel* LoadModelFromString(const std::string& xml, const std::string& name,
                             const std::string& shown) {
  const std::string who = shown.empty() ? name : shown;
  if (xml.empty()) throw InputError(who + ": the model is empty");
  const std::string key = CompileKey(xml, name);
  if (mjModel* m = CopyCompiled(key, who)) return m;
  if (xml.size() > static_cast<size_t>(std::numeric_limits<int>::max() / 2))
    throw InputError(who + ": the model is too large");
  // mjVFS holds mjMAXVFS names of mjMAXVFSNAME bytes (2 MB in 2.2.2): keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mjVFS* v = vfs.get();
  const char* file = name.c_str();
  const int size = static_cast<int>(xml.size());
  int staged = -1;
  CallMujoco(who + ": staging the model", [v, file, size, &staged] {
    mj_defaultVFS(v);
    staged = mj_makeEmptyFileVFS(v, file, size);
  });
  if (staged != 0) {
    mj_deleteVFS(v);
    throw InputError(who + ": cannot stage the model for MuJoCo");
  }
  std::memcpy(v->filedata[mj_findFileVFS(v, file)], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = nullptr;
  std::string raised;
  const bool ok =
      TryMujoco([v, file, &err, &m] { m = mj_loadXML(file, v, err, sizeof(err)); }, &raised);
  mj_deleteVFS(v);
  if (!ok) throw MujocoError(who + ": mj_loadXML: MuJoCo error: " + OneLineMessage(raised.c_str()));
  if (!m)
    throw InputError(who + ": MuJoCo rejected the model: " +
                     (err[0] ? OneLineMessage(err) : std::string("no reason given")));
  try {
    KeepCompiled(key, m, who);
  } catch (...) {
    mj_deleteModel(m);
    throw;
  }
  return m;
}

}  // namespace fb
