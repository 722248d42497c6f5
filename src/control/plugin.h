// Controllers from outside forcebench: a shared library built against the installed headers
// that forcebench loads with `--plugin PATH` (control/plugin_loader.h). The plugin writes its
// controller as a built-in one is written (a Controller subclass, a params struct with
// Visit(), ControllerRow) and ends with one line:
//
//   void AddMyControllers(std::vector<fb::ControllerEntry>& rows) {
//     rows.push_back(fb::ControllerRow<MyController, MyParams>("my-ctrl", "one line", nullptr,
//                                                              nullptr));
//   }
//   FORCEBENCH_PLUGIN(AddMyControllers)
//
// and links forcebench::plugin (find_package(forcebench)), which links the static control and
// core libraries into the plugin itself and hides their symbols (examples/plugin_controller/).
//
// The entry points are C functions so that forcebench can ask the version before it touches a
// C++ type: forcebench_plugin_abi_version() first, then forcebench_plugin_build_tag() (the
// forcebench version, the C++ library ABI and the sizes of the types that cross), and only
// when both match forcebench_plugin_controllers(). A plugin is never unloaded.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "control/registry.h"
#include "core/build_info.h"

namespace fb {

// Bumped whenever a type that crosses the plugin boundary changes (ControllerEntry, Controller,
// SectionType, ParamSpec, ControlInput/Output, DerivedValues).
inline constexpr int kPluginAbiVersion = 1;

// Identical in forcebench and in a plugin built against the same installed headers with a
// compatible compiler and C++ library.
inline std::string PluginBuildTag() {
  std::string t =
      std::string("forcebench ") + kVersion + ", plugin ABI " + std::to_string(kPluginAbiVersion);
#if defined(__GLIBCXX__)
  t += ", libstdc++ cxx11-abi " + std::to_string(_GLIBCXX_USE_CXX11_ABI);
#elif defined(_LIBCPP_VERSION)
  t += ", libc++ abi " + std::to_string(_LIBCPP_ABI_VERSION);
#endif
  t += ", sizes " + std::to_string(sizeof(ControllerEntry)) + "/" +
       std::to_string(sizeof(SectionType)) + "/" + std::to_string(sizeof(ParamSpec)) + "/" +
       std::to_string(sizeof(ControlOutput)) + "/" + std::to_string(sizeof(std::string)) + "/" +
       std::to_string(sizeof(std::function<void()>));
  return t;
}

}  // namespace fb

#define FB_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

// Defines the plugin's entry points; fill is a function void(std::vector<fb::ControllerEntry>&)
// appending the plugin's rows (at least one; names must not clash with other controllers).
#define FORCEBENCH_PLUGIN(fill)                                                                   \
  FB_PLUGIN_EXPORT int forcebench_plugin_abi_version() { return ::fb::kPluginAbiVersion; }        \
  FB_PLUGIN_EXPORT const char* forcebench_plugin_build_tag() {                                    \
    static const std::string tag = ::fb::PluginBuildTag();                                        \
    return tag.c_str();                                                                           \
  }                                                                                               \
  FB_PLUGIN_EXPORT void forcebench_plugin_controllers(std::vector<::fb::ControllerEntry>* rows) { \
    fill(*rows);                                                                                  \
  }
