// MuJoCo 2.2.2's process-wide error and warning handlers, replaced once (the default error
// handler waits on stdin and exits). Errors longjmp back to the guarded call and become an
// exception or a value; warnings are counted and kept for the run log.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace fb {

// Installs forcebench's handlers (idempotent).
void InstallMujocoHandlers();

// mj_step under the error guard. Returns false and sets *error when MuJoCo raised an error.
bool GuardedStep(const mjModel* m, mjData* d, std::string* error);
bool GuardedForward(const mjModel* m, mjData* d, std::string* error);

// Warnings MuJoCo printed through mju_user_warning since the last call (moved out).
std::vector<std::string> TakeMujocoWarnings();

// Sum of the counters that mean the state was bad and MuJoCo reset or zeroed it
// (bad qpos/qvel/qacc, bad ctrl, inertia, contact/constraint buffer full).
int DivergenceWarningCount(const mjData* d);
// The name of the first counter that is set, e.g. "mjWARN_BADQACC", or "".
std::string FirstDivergenceWarning(const mjData* d);

// Loads MJCF from a string (as if it were the file `name`); throws InputError "<shown>: ..."
// with MuJoCo's message on one line on failure (shown defaults to name). Every MuJoCo call in
// it runs under the error guard.
mjModel* LoadModelFromString(const std::string& xml, const std::string& name,
                             const std::string& shown = "");

}  // namespace fb
