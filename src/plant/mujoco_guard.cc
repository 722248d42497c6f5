#include "plant/mujoco_guard.h"

#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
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

namespace {

// Stages xml in vfs and parses it, all under the error guard: an mju_error (a size MuJoCo
// refuses, a failed allocation) longjmps back here. No object with a destructor lives in the
// guarded region. Returns the model, or null with *err (and *mj_error when MuJoCo raised one).
mjModel* GuardedLoad(const char* xml, int size, const char* name, mjVFS* vfs, char* err,
                     int err_size, bool* mj_error) {
  std::jmp_buf here;
  std::jmp_buf* outer = g_jump;
  g_jump = &here;
  if (setjmp(here) != 0) {
    g_jump = outer;
    *mj_error = true;
    std::snprintf(err, static_cast<size_t>(err_size), "%s", g_error);
    return nullptr;
  }
  mjModel* m = nullptr;
  if (mj_makeEmptyFileVFS(vfs, name, size) != 0) {
    std::snprintf(err, static_cast<size_t>(err_size), "cannot stage the model for MuJoCo");
  } else {
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs, name)], xml, static_cast<size_t>(size));
    m = mj_loadXML(name, vfs, err, err_size);
  }
  g_jump = outer;
  return m;
}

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
  InstallMujocoHandlers();
  const std::string who = shown.empty() ? name : shown;
  if (xml.empty()) throw InputError(who + ": the model is empty");
  if (xml.size() > static_cast<size_t>(std::numeric_limits<int>::max() / 2))
    throw InputError(who + ": the model is too large");
  // mjVFS is about 2 MB in 2.2.2: keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  char err[sizeof(g_error)] = "";
  bool mj_error = false;
  mjModel* m = GuardedLoad(xml.data(), static_cast<int>(xml.size()), name.c_str(), vfs.get(), err,
                           sizeof(err), &mj_error);
  mj_deleteVFS(vfs.get());
  if (!m)
    throw InputError(who + ": MuJoCo rejected the model: " +
                     (err[0] ? OneLineMessage(err) : std::string("no reason given")));
  return m;
}

}  // namespace fb
