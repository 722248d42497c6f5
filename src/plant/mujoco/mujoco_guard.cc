#include "plant/mujoco/mujoco_guard.h"

#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

mjModel* LoadModelFromString(const std::string& xml, const std::string& name,
                             const std::string& shown) {
  const std::string who = shown.empty() ? name : shown;
  if (xml.empty()) throw InputError(who + ": the model is empty");
  if (xml.size() > static_cast<size_t>(std::numeric_limits<int>::max() / 2))
    throw InputError(who + ": the model is too large");
  // mjVFS is about 2 MB in 2.2.2: keep it off the stack.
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
  return m;
}

}  // namespace fb
