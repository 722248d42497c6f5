// Finding and loading the MJCF files in models/.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace fb {

// The models folder (core/data_paths.h): $FORCEBENCH_MODELS if set; else share/forcebench/models
// of the installation the running code belongs to, or the source tree's models/ in a build-tree
// run; "" when there is neither.
std::string ModelsDir();
// The text of models/<file>; throws InputError naming the path when it is missing, a folder,
// unreadable, empty or larger than any model (64 MB).
std::string ReadModelFile(const std::string& file);

// Text of v that MuJoCo's parser reads back as exactly the same double (%.17g).
std::string MjcfNumber(double v);

// The MuJoCo library's version as "2.2.2" (mj_version() is 222).
std::string MujocoVersionText();

// mjINT_EULER etc. from "Euler" | "RK4" | "implicit".
int IntegratorFromName(const std::string& name);

// "" when timeconst_s >= steps * timestep_s, else "<key>: <value> is below <steps> * timestep_s
// = <steps dt> (<why>)". Two steps is MuJoCo's own floor, below which it silently clamps a
// solref time constant; a model may need more.
std::string CheckTimeConstant(const std::string& key, double timeconst_s, double timestep_s,
                              int steps = 2,
                              const std::string& why = "MuJoCo would silently clamp it");

}  // namespace fb
