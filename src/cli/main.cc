// forcebench: a benchmark harness for robot contact force-tracking controllers.
//
// This is the boundary of the program: every exception ends here as one line on stderr and an
// exit code (docs/reference/exit-codes.md): 2 for bad input or an environment that cannot work (a
// missing model, a full disk, no memory), 1 for an internal error, worded as such.
#include <mujoco/mujoco.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <new>
#include <string>

#include "cli/commands.h"
#include "control/plugin_loader.h"
#include "core/build_info.h"
#include "core/errors.h"
#include "core/text.h"
#include "plant/mujoco/model_files.h"
#include "record/renderer.h"

namespace {

void PrintError(const std::string& what) {
  std::fprintf(stderr, "forcebench: error: %s\n", fb::OneLine(what).c_str());
}

// An exception that escapes a worker thread or a destructor ends up here instead of abort().
[[noreturn]] void OnTerminate() {
  std::fprintf(stderr, "forcebench: internal error: the program had to stop (std::terminate)\n");
  std::_Exit(fb::kExitRunFailed);
}

// CLI11 reports a missing subcommand without naming what was typed instead.
std::string UnknownCommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  const std::string word = argv[1];
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->check_name(word)) return "";
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return "unknown command " + fb::Quoted(word) + "; the commands are: " + names;
}

int Run(CLI::App& app, int argc, char** argv, const int& exit_code) {
  try {
    const std::string unknown = UnknownCommand(app, argc, argv);
    if (!unknown.empty()) {
      PrintError(unknown);
      return fb::kExitBadInput;
    }
    app.parse(argc, argv);
    return exit_code;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    PrintError(std::string(e.what()) + " (forcebench --help lists the options)");
    return fb::kExitBadInput;
  } catch (const fb::InputError& e) {
    PrintError(e.what());
    return fb::kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    PrintError(e.what());  // a path of the user's or of the environment
    return fb::kExitBadInput;
  } catch (const std::bad_alloc&) {
    PrintError("out of memory");
    return fb::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "forcebench: internal error (a bug, please report it): %s\n",
                 fb::OneLine(e.what()).c_str());
    return fb::kExitRunFailed;
  } catch (...) {
    std::fprintf(stderr, "forcebench: internal error (a bug, please report it): unknown\n");
    return fb::kExitRunFailed;
  }
}

// "forcebench 0.x.y (MuJoCo 2.2.2, rendering: OSMesa)": what this binary can do. Called only
// for --version: it opens the rendering module to tell (a build with rendering whose module
// cannot be opened says "rendering: none (why)").
std::string VersionText() {
  const bool can = fb::RenderingAvailable();
  return std::string("forcebench ") + fb::kVersion + " (MuJoCo " + fb::MujocoVersionText() +
         ", rendering: " + (can ? "OSMesa" : "none") +
         (!can && FB_HAVE_RENDER ? " (" + fb::RenderingUnavailableReason() + ")" : "") + ")";
}

}  // namespace

int main(int argc, char** argv) {
  std::set_terminate(OnTerminate);
  int rc = fb::kExitOk;
  {
    CLI::App app{
        "forcebench: reproducible benchmarks of robot contact force-tracking controllers.\n"
        "Exit codes: 0 ok, 1 a run diverged or a check failed, 2 bad input."};
    app.set_version_flag("--version", std::function<std::string()>(VersionText),
                         "print the version and what this build has");
    app.require_subcommand(1);
    // Controller plugins (control/plugin.h), loaded before any command runs; --plugin may also
    // follow the command (fallthrough).
    std::vector<std::string> plugins;
    app.add_option("--plugin", plugins,
                   "load controllers from a plugin (.so) or a folder of them; repeatable, before "
                   "or after the command; FORCEBENCH_PLUGINS=PATH:PATH adds more")
        ->type_name("PATH")
        ->allow_extra_args(false);  // one path per --plugin: what follows is the command's
    app.fallthrough();
    app.parse_complete_callback([&plugins] {
      fb::LoadPlugins(fb::PluginPathsFromEnvironment());
      fb::LoadPlugins(plugins);
    });
    int exit_code = fb::kExitOk;
    fb::AddRunCommand(app, &exit_code);
    fb::AddValidateCommand(app, &exit_code);
    fb::AddListCommand(app, &exit_code);
    fb::AddBaselineCommand(app, &exit_code);
    fb::AddCheckCommand(app, &exit_code);
    fb::AddCompareCommand(app, &exit_code);
    fb::AddSweepCommand(app, &exit_code);
    fb::AddCheckControllerCommand(app, &exit_code);
    fb::AddTuneCommand(app, &exit_code);
    fb::AddBenchCommand(app, &exit_code);
    fb::AddNewCommand(app, &exit_code);
    rc = Run(app, argc, argv, exit_code);
  }
  // Output that did not arrive (a full disk, a closed pipe) is a failure, not a success.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int err = errno;
    std::fprintf(stderr, "forcebench: error: cannot write to standard output (%s)\n",
                 err ? std::strerror(err) : "write error");
    if (rc == fb::kExitOk) rc = fb::kExitBadInput;
  }
  if (std::fflush(stderr) != 0 || std::ferror(stderr)) {
    if (rc == fb::kExitOk) rc = fb::kExitBadInput;
  }
  return rc;
}
