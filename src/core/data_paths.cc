#include "core/data_paths.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fb {
namespace {

namespace fs = std::filesystem;

// Each kind of data: its overriding variable (or none), its place in an installation (relative
// to the prefix, CMake's GNUInstallDirs folders) and in a build-tree run (absolute).
struct Place {
  const char* env;
  const char* what;
  const char* installed;
  const char* build_tree;
};

const Place& PlaceOf(Data d) {
  static const Place kPlaces[] = {
      {"FORCEBENCH_MODELS", "the models folder", FB_INSTALL_DATADIR "/forcebench/models",
       FB_SOURCE_DIR "/models"},
      {nullptr, "the shipped presets", FB_INSTALL_DATADIR "/forcebench/presets",
       FB_SOURCE_DIR "/scenarios/presets"},
      {nullptr, "the shipped suites", FB_INSTALL_DATADIR "/forcebench/scenarios",
       FB_SOURCE_DIR "/scenarios"},
      {nullptr, "the plotting scripts", FB_INSTALL_DATADIR "/forcebench/scripts",
       FB_SOURCE_DIR "/scripts"},
      {"FORCEBENCH_RENDER_MODULE", "the rendering module",
       FB_INSTALL_LIBDIR "/libforcebench_render.so", FB_BUILD_DIR "/libforcebench_render.so"},
  };
  return kPlaces[static_cast<int>(d)];
}

std::string& PackageDir() {
  static std::string dir;
  return dir;
}

// The file this code was loaded from: a shared object's path, or the main program's.
std::string CodeFile() {
  Dl_info info;
  link_map* map = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&CodeFile), &info, reinterpret_cast<void**>(&map),
              RTLD_DL_LINKMAP) != 0 &&
      map != nullptr && map->l_name != nullptr && map->l_name[0] != '\0')
    return map->l_name;
  // The main program's link map has no name (dladdr would give argv[0]).
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "" : exe.string();
}

fs::path Canonical(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

bool IsInstallPrefix(const fs::path& prefix) {
  std::error_code ec;
  return fs::is_directory(prefix / FB_INSTALL_DATADIR / "forcebench", ec);
}

// PREFIX when folder is PREFIX/<rel> (rel: "bin", "lib", "lib/x86_64-linux-gnu"), else "".
fs::path PrefixOf(const fs::path& folder, const fs::path& rel) {
  fs::path f = folder;
  for (auto it = rel.end(); it != rel.begin();) {
    --it;
    if (it->empty()) continue;
    if (f.filename() != *it) return {};
    f = f.parent_path();
  }
  return f;
}

bool Inside(const fs::path& file, const fs::path& dir) {
  const fs::path rel = Canonical(file).lexically_relative(Canonical(dir));
  return !rel.empty() && *rel.begin() != "..";
}

struct Origin {
  enum Kind { kNone, kInstalled, kBuildTree } kind = kNone;
  fs::path root;    // the prefix, or the build folder
  std::string why;  // for kNone: where it looked
};

Origin Find() {
  const std::string package = PackageDir();
  if (!package.empty()) {
    if (IsInstallPrefix(package)) return {Origin::kInstalled, Canonical(package), ""};
    if (Canonical(package) == Canonical(FB_BUILD_DIR))
      return {Origin::kBuildTree, Canonical(FB_BUILD_DIR), ""};
  }
  const std::string file = CodeFile();
  if (!file.empty()) {
    const fs::path folder = Canonical(fs::path(file).parent_path());
    for (const char* rel : {FB_INSTALL_BINDIR, FB_INSTALL_LIBDIR}) {
      const fs::path prefix = PrefixOf(folder, rel);
      if (!prefix.empty() && IsInstallPrefix(prefix)) return {Origin::kInstalled, prefix, ""};
    }
    if (Inside(file, FB_BUILD_DIR)) return {Origin::kBuildTree, Canonical(FB_BUILD_DIR), ""};
  }
  Origin none;
  none.why = (file.empty() ? std::string("the running program") : file) +
             " is in no forcebench installation (PREFIX/" FB_INSTALL_BINDIR " or PREFIX/" +
             std::string(FB_INSTALL_LIBDIR) +
             " beside PREFIX/" FB_INSTALL_DATADIR
             "/forcebench) nor in the build tree " FB_BUILD_DIR;
  if (!package.empty())
    none.why +=
        ", and its package folder " + package + " holds no " FB_INSTALL_DATADIR "/forcebench";
  return none;
}

const Origin& Where() {
  static const Origin origin = Find();
  return origin;
}

}  // namespace

std::string DataPath(Data what) {
  const Place& p = PlaceOf(what);
  if (p.env != nullptr)
    if (const char* v = std::getenv(p.env); v != nullptr && *v != '\0') return v;
  const Origin& o = Where();
  if (o.kind == Origin::kInstalled) return (o.root / p.installed).string();
  if (o.kind == Origin::kBuildTree) return p.build_tree;
  return "";
}

std::string DataNotFound(Data what) {
  const Place& p = PlaceOf(what);
  return std::string(p.what) + " not found: " + Where().why +
         (p.env != nullptr ? std::string("; set ") + p.env + " to its path" : std::string());
}

std::string DataOrigin() {
  const Origin& o = Where();
  if (o.kind == Origin::kInstalled) return "the installation " + o.root.string();
  if (o.kind == Origin::kBuildTree)
    return "the build tree " + o.root.string() + " (source " FB_SOURCE_DIR ")";
  return "none (" + o.why + ")";
}

std::string DataRoot() { return Where().kind == Origin::kNone ? "" : Where().root.string(); }

bool UsePackageDir(const char* dir) {
  if (PackageDir().empty() && dir != nullptr) PackageDir() = dir;
  return true;
}

}  // namespace fb
