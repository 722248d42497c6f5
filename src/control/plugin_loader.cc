#include "control/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>

#include "control/plugin.h"
#include "core/errors.h"
#include "core/file_text.h"
#include "core/sha256.h"

namespace fb {
namespace {

std::mutex g_mutex;
std::vector<std::string> g_loaded;            // canonical paths
std::map<std::string, std::string> g_sha256;  // canonical path -> SHA-256 of its bytes

using AbiFn = int (*)();
using TagFn = const char* (*)();
using RowsFn = void (*)(std::vector<ControllerEntry>*);

template <class F>
F Symbol(void* handle, const char* name, const std::string& path) {
  dlerror();
  void* s = dlsym(handle, name);
  if (s == nullptr)
    throw InputError(path + ": not a forcebench plugin (no " + name +
                     "; a plugin ends with FORCEBENCH_PLUGIN(...) from control/plugin.h)");
  return reinterpret_cast<F>(s);
}

}  // namespace

std::vector<std::string> LoadPlugin(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw InputError("--plugin: an empty path; expected a plugin file (.so)");
  if (!fs::exists(path, ec)) throw InputError(path + ": no such plugin file");
  if (fs::is_directory(path, ec))
    throw InputError(path + ": a folder, expected a plugin file (.so)");
  const std::string canonical = fs::canonical(path, ec).string();
  if (ec) throw InputError(path + ": cannot resolve the path (" + ec.message() + ")");
  std::lock_guard lock(g_mutex);
  if (std::find(g_loaded.begin(), g_loaded.end(), canonical) != g_loaded.end()) return {};
  // Hashed before dlopen maps it: the bytes that identify the controller in metrics.json.
  const std::string sha256 = Sha256Hex(FileText(canonical));
  // RTLD_LOCAL: the plugin's symbols stay its own (it carries its copy of forcebench's control
  // and core code), so two plugins cannot clash; RTLD_NOW: a missing symbol fails here.
  void* h = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h == nullptr) {
    const char* why = dlerror();
    throw InputError(path + ": cannot load the plugin (" + (why ? why : "dlopen failed") + ")");
  }
  const int abi = Symbol<AbiFn>(h, "forcebench_plugin_abi_version", path)();
  if (abi != kPluginAbiVersion)
    throw InputError(path + ": plugin ABI version " + std::to_string(abi) +
                     ", this forcebench loads version " + std::to_string(kPluginAbiVersion) +
                     "; rebuild the plugin against this forcebench's installed headers");
  const char* tag = Symbol<TagFn>(h, "forcebench_plugin_build_tag", path)();
  const std::string mine = PluginBuildTag();
  if (tag == nullptr || mine != tag)
    throw InputError(path + ": plugin built for \"" + (tag ? tag : "?") +
                     "\", this forcebench is \"" + mine +
                     "\"; rebuild the plugin against this forcebench's installed headers");
  const RowsFn rows_fn = Symbol<RowsFn>(h, "forcebench_plugin_controllers", path);
  std::vector<ControllerEntry> rows;
  try {
    rows_fn(&rows);
  } catch (const std::exception& e) {
    throw InputError(path + ": the plugin failed while listing its controllers: " + e.what());
  } catch (...) {
    throw InputError(path + ": the plugin failed while listing its controllers");
  }
  if (rows.empty()) throw InputError(path + ": the plugin registers no controller");
  std::vector<std::string> names;
  for (const ControllerEntry& e : rows) names.push_back(e.name());
  RegisterControllers(std::move(rows), canonical);
  g_loaded.push_back(canonical);
  g_sha256[canonical] = sha256;
  return names;
}

std::vector<std::string> LoadPlugins(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (!p.empty() && fs::is_directory(p, ec)) {
      std::vector<std::string> in;
      for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().extension() == ".so") in.push_back(it->path().string());
      if (ec) throw InputError(p + ": cannot read the plugin folder (" + ec.message() + ")");
      if (in.empty()) throw InputError(p + ": the plugin folder holds no .so file");
      std::sort(in.begin(), in.end());
      files.insert(files.end(), in.begin(), in.end());
    } else {
      files.push_back(p);
    }
  }
  for (const std::string& f : files) LoadPlugin(f);
  return files;
}

std::vector<std::string> PluginPathsFromEnvironment() {
  std::vector<std::string> out;
  const char* v = std::getenv("FORCEBENCH_PLUGINS");
  if (v == nullptr) return out;
  std::string s(v);
  size_t start = 0;
  while (start <= s.size()) {
    const size_t end = std::min(s.find(':', start), s.size());
    if (end > start) out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::vector<std::string> LoadedPlugins() {
  std::lock_guard lock(g_mutex);
  return g_loaded;
}

std::string LoadedPluginSha256(const std::string& canonical) {
  std::lock_guard lock(g_mutex);
  const auto it = g_sha256.find(canonical);
  return it == g_sha256.end() ? "" : it->second;
}

}  // namespace fb
