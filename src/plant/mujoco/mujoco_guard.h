// MuJoCo 2.2.2's process-wide error and warning handlers, replaced once (the default error
// handler waits on stdin and exits) and never swapped afterwards. An error longjmps back to
// the guarded call that raised it, on the thread that made the call, and becomes an exception
// or a value there; warnings are kept per thread for the run log.
//
// Threads: the handlers are installed (std::call_once) by the first guarded call or by
// InstallMujocoHandlers(), and every MuJoCo call that can raise an error goes through the
// guard, so no call ever meets the default handler. MuJoCo's compiler reports its own errors
// through thread-local handlers of its own and leaves the global ones alone.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/errors.h"

namespace fb {

// An error MuJoCo raised (mju_error) in a guarded call: "<what>: MuJoCo error: <message>".
class MujocoError : public InputError {
 public:
  using InputError::InputError;
};

// Installs forcebench's handlers (idempotent, thread-safe).
void InstallMujocoHandlers();

namespace detail {
// Runs fn(arg) with errors caught; false and *error (when not null) set after an error.
bool RunGuarded(void (*fn)(void*), void* arg, std::string* error);
}  // namespace detail

// Runs f() under the error guard: false (and *error set) when MuJoCo raised an error inside.
// f must only call MuJoCo's C API and store plain results: an error longjmps out of it, so no
// object with a destructor may live in its body (a lambda capturing by reference is fine).
template <class F>
bool TryMujoco(F&& f, std::string* error) {
  using Fn = std::remove_reference_t<F>;
  return detail::RunGuarded([](void* p) { (*static_cast<Fn*>(p))(); },
                            const_cast<void*>(static_cast<const void*>(std::addressof(f))), error);
}

// As TryMujoco, but an error throws MujocoError naming what was being done.
template <class F>
void CallMujoco(const std::string& what, F&& f) {
  std::string error;
  if (!TryMujoco(std::forward<F>(f), &error)) throw MujocoError(what + ": MuJoCo error: " + error);
}

// mj_step / mj_forward under the error guard. Return false and set *error on a MuJoCo error.
bool GuardedStep(const mjModel* m, mjData* d, std::string* error);
bool GuardedForward(const mjModel* m, mjData* d, std::string* error);

// One physics step, to the same state as mj_step, for a caller that reads sensors itself with
// a forward pass: the stages up to and including `valid` (an mjtStage: mjSTAGE_NONE, _POS, _VEL,
// or _ACC for the whole pass, so that the step only integrates) are taken as already computed
// for the current state and inputs (by mj_forward at this state, with nothing those stages read
// changed since), and sensors are not evaluated, so sensordata keeps its values. mj_step's
// checks run as in mj_step; a check that resets the state recomputes every stage. Euler and RK4;
// the implicit integrator (whose step 2.2.2 does not export) runs mj_step.
bool GuardedStepFrom(const mjModel* m, mjData* d, int valid, std::string* error);
// Whether GuardedStepFrom reuses the forward pass for m (false: it runs mj_step).
bool StepReusesForward(const mjModel* m);

// Guarded allocation and set-up calls; a MuJoCo error throws MujocoError naming model_name.
mjData* MakeData(const mjModel* m, const std::string& model_name);
void SetConst(mjModel* m, mjData* d, const std::string& model_name);
void ResetData(const mjModel* m, mjData* d, const std::string& model_name);

// Warnings MuJoCo reported through mju_user_warning on this thread since the last call (moved
// out). Each thread has its own list, so a run sees only the warnings of its own calls.
std::vector<std::string> TakeMujocoWarnings();

// Sum of the counters that mean the state was bad and MuJoCo reset or zeroed it
// (bad qpos/qvel/qacc, bad ctrl, inertia, contact/constraint buffer full).
int DivergenceWarningCount(const mjData* d);
// The name of the first counter that is set, e.g. "mjWARN_BADQACC", or "".
std::string FirstDivergenceWarning(const mjData* d);

// Loads MJCF from a string (as if it were the file `name`); throws InputError "<shown>: ..."
// with MuJoCo's message on one line on failure (shown defaults to name). Thread-safe: the text
// goes through a private VFS, every MuJoCo call runs under the error guard, and MuJoCo
// serialises its parser internally. The process keeps the last 8 compiles by name and text, and
// a text compiled before is copied (mj_copyModel) instead of compiled again.
mjModel* LoadModelFromString(const std::string& xml, const std::string& name,
                             const std::string& shown = "");

}  // namespace fb
