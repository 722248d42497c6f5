// Loading controller plugins (control/plugin.h) into the registry, from `--plugin PATH` and the
// FORCEBENCH_PLUGINS variable. Every failure is an InputError naming the file: no such file,
// dlopen's own message, not a plugin (no entry point), an ABI version or build tag that differs
// from this forcebench's, a plugin that throws or registers nothing, or a controller name that
// is already taken. A plugin is loaded once (the same file named twice is loaded once) and never
// unloaded. Not for use while another thread loads plugins; lookups during a load are safe.
#pragma once

#include <string>
#include <vector>

namespace fb {

// Loads one plugin file and registers its controllers; returns their names.
std::vector<std::string> LoadPlugin(const std::string& path);

// Each path a plugin file or a folder (its *.so files, sorted; none is an error). Returns the
// files loaded, in order.
std::vector<std::string> LoadPlugins(const std::vector<std::string>& paths);

// The paths of FORCEBENCH_PLUGINS (separated by ':'), empty ones dropped.
std::vector<std::string> PluginPathsFromEnvironment();

// The canonical paths of the plugins loaded so far, in load order.
std::vector<std::string> LoadedPlugins();

// The SHA-256 (hex) of the bytes of the plugin file loaded from canonical (a path of
// LoadedPlugins, a controller's origin), read when it was loaded; "" for any other path.
std::string LoadedPluginSha256(const std::string& canonical);

}  // namespace fb
