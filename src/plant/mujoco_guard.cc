#include "plant/mujoco_guard.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>

#include "core/errors.h"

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

// The guarded region holds no object with a destructor, so longjmp out of it is well defined.
template <void (*F)(const mjModel*, mjData*)>
bool Guarded(const mjModel* m, mjData* d, std::string* error) {
  std::jmp_buf here;
  std::jmp_buf* outer = g_jump;
  g_jump = &here;
  if (setjmp(here) != 0) {
    g_jump = outer;
    if (error) *error = g_error;
    return false;
  }
  F(m, d);
  g_jump = outer;
  return true;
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

bool GuardedStep(const mjModel* m, mjData* d, std::string* error) {
  return Guarded<mj_step>(m, d, error);
}

bool GuardedForward(const mjModel* m, mjData* d, std::string* error) {
  return Guarded<mj_forward>(m, d, error);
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

mjModel* LoadModelFromString(const std::string& xml, const std::string& name) {
  InstallMujocoHandlers();
  // mjVFS is about 2 MB in 2.2.2: keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw InputError(name + ": cannot stage the model for MuJoCo");
  }
  const int idx = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) throw InputError(name + ": MuJoCo rejected the model: " + err);
  return m;
}

}  // namespace fb
