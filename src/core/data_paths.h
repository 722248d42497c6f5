// Where forcebench's data files are: the models, the shipped presets and suites, the plotting
// scripts and the rendering module. One resolver for all of them, so that an installation moved
// to another folder keeps working and an installed program never reads a source tree.
//
// The data belongs to the installation or build tree the running code came from:
//   1. the package a program was built against (find_package(forcebench) compiles a file into
//      the program that calls UsePackageDir with the package's folder);
//   2. the file that holds this code (dladdr; /proc/self/exe for the main program): PREFIX/bin/
//      forcebench, or any file under a PREFIX with share/forcebench, is an installation;
//   3. a file under the build folder this code was compiled in is a build-tree run, whose data
//      is the source tree's (models/, scenarios/, scripts/) and the build folder's module.
// An environment variable, where a kind has one, overrides all of these.
#pragma once

#include <string>

namespace fb {

enum class Data {
  kModels,        // the MJCF models; FORCEBENCH_MODELS overrides
  kPresets,       // the shipped preset files (FORCEBENCH_PRESET_PATH adds folders before them)
  kSuites,        // the shipped scenario suites (paper-sim/, arm-sim/, paper-exp/, ...)
  kScripts,       // plot_runs.py, plot_sweep.py
  kRenderModule,  // libforcebench_render.so; FORCEBENCH_RENDER_MODULE overrides
};

// The path of `what`, or "" when the running code belongs to no installation or build tree
// that has it (DataNotFound says why). The environment variable, when set, is used as given.
std::string DataPath(Data what);

// Why DataPath(what) is "", as a clause for an error message: what was looked for, from where,
// and the variable that names it.
std::string DataNotFound(Data what);

// The installation or build tree the running code's data comes from, as a phrase:
// "the installation /opt/fb", "the build tree /src/build (source /src)", or "none" with why.
std::string DataOrigin();

// The folder that find_package(forcebench) takes as CMAKE_PREFIX_PATH for the running code's
// installation (its prefix) or build tree (the build folder); "" when there is neither.
std::string DataRoot();

// Records the folder of the package a program was built against (an install prefix, or the
// build folder of a build-tree package). Called before main by the file that
// find_package(forcebench) compiles into every program linking forcebench::forcebench; the
// first call wins. Returns true.
bool UsePackageDir(const char* dir);

}  // namespace fb
