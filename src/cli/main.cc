// forcebench: a benchmark harness for robot contact force-tracking controllers.
//
// This is the boundary of the program: every exception ends here as one line on stderr and an
// exit code (docs/reference/exit-codes.md): 2 for bad input or an environment that cannot work (a
// missing model, a full disk, no memory), 1 for an internal error, worded as such.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <vector>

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

// The command the arguments name: the first word that is not an option or the value of the
// global --plugin; nullptr when there is none. *word is that word ("" for none).
CLI::App* CommandOf(CLI::App& app, int argc, char** argv, std::string* word) {
  word->clear();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plugin") {
      ++i;
      continue;
    }
    if (a.empty() || a[0] == '-') continue;
    *word = a;
    for (CLI::App* sub : app.get_subcommands({}))
      if (sub->check_name(a)) return sub;
    return nullptr;
  }
  return nullptr;
}

std::vector<std::string> CommandNames(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

// "unknown command "rnu" (did you mean run?); the commands are: run, validate, ...".
std::string UnknownCommand(CLI::App& app, const std::string& word) {
  const std::vector<std::string> names = CommandNames(app);
  return "unknown command " + fb::Quoted(word) + fb::DidYouMean(word, names) +
         "; the commands are: " + fb::NameList(names) + "; see forcebench help";
}

// The option names a command accepts ("--out", "-o"), its own and the program's.
std::vector<std::string> OptionNames(const CLI::App& app, const CLI::App* cmd) {
  std::vector<std::string> names;
  for (const CLI::App* a : {cmd, &app}) {
    if (a == nullptr) continue;
    for (const CLI::Option* o : a->get_options()) {
      for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
      for (const std::string& sn : o->get_snames()) names.push_back("-" + sn);
    }
  }
  return names;
}

// "unknown option --outt (did you mean --out?)" for each argument that names no option of the
// command (nor of the program), or "" when every one does. The value of an option that takes
// one is skipped only for --plugin: this is asked after CLI11 failed, to name the likelier cause.
std::string UnknownOptions(const CLI::App& app, const CLI::App* cmd, int argc, char** argv) {
  const std::vector<std::string> options = OptionNames(app, cmd);
  std::string what;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plugin") ++i;
    if (a.size() < 2 || a[0] != '-' || a == "--") continue;
    const std::string name = a.substr(0, a.find('='));
    if (std::find(options.begin(), options.end(), name) != options.end()) continue;
    // A cluster of short flags (-qh) or a negative number is not a misspelt long option.
    if (a[1] != '-') continue;
    what += (what.empty() ? "" : "; ") + ("unknown option " + name + fb::DidYouMean(name, options));
  }
  return what;
}

// CLI11's message in the project's words: what is wrong, with the command it concerns and
// where its help is. "run: unknown option --outt (did you mean --out?); see forcebench help run"
std::string ParseErrorText(const CLI::ParseError& e, CLI::App& app, const CLI::App* cmd, int argc,
                           char** argv) {
  std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    // "The following argument(s) was/were not expected: A B"
    const std::size_t colon = what.find(": ");
    std::istringstream items(colon == std::string::npos ? what : what.substr(colon + 2));
    const std::vector<std::string> options = OptionNames(app, cmd);
    what.clear();
    for (std::string item; items >> item;) {
      what += what.empty() ? "" : "; ";
      if (item.size() > 1 && item[0] == '-')
        what += "unknown option " + item + fb::DidYouMean(item.substr(0, item.find('=')), options);
      else
        what += "unexpected argument " + fb::Quoted(item);
    }
  } else if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
    // CLI11 asks for what is missing before it names what it did not know: a misspelt option
    // is the likelier cause.
    const std::string unknown = UnknownOptions(app, cmd, argc, argv);
    if (!unknown.empty())
      what = unknown;
    else if (cmd == nullptr)
      what = "give a command: " + fb::NameList(CommandNames(app));
  } else if (dynamic_cast<const CLI::ConversionError*>(&e) != nullptr &&
             what.rfind("Could not convert: ", 0) == 0) {
    // "Could not convert: --jobs = abc"
    const std::string rest = what.substr(19);
    const std::size_t eq = rest.find(" = ");
    if (eq != std::string::npos)
      what = rest.substr(0, eq) + ": " + fb::Quoted(rest.substr(eq + 3)) + " is not a valid value";
  }
  if (cmd == nullptr) return what + "; see forcebench help";
  return cmd->get_name() + ": " + what + "; see forcebench help " + cmd->get_name();
}

int Run(CLI::App& app, int argc, char** argv, const int& exit_code) {
  std::string word;
  const CLI::App* cmd = CommandOf(app, argc, argv, &word);
  try {
    if (cmd == nullptr && !word.empty()) {
      PrintError(UnknownCommand(app, word));
      return fb::kExitBadInput;
    }
    app.parse(argc, argv);
    return exit_code;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    PrintError(ParseErrorText(e, app, cmd, argc, argv));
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

// forcebench help [COMMAND]: what forcebench --help or forcebench COMMAND --help prints.
void AddHelpCommand(CLI::App& app, int* exit_code) {
  auto topic = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "help",
      "Print the commands, or one command's options (the same as forcebench COMMAND "
      "--help)");
  cmd->add_option("COMMAND", *topic, "the command to describe")->type_name("");
  cmd->callback([&app, topic, exit_code] {
    const std::string prog = app.get_name();
    if (topic->empty()) {
      std::fputs(app.get_formatter()->make_help(&app, prog, CLI::AppFormatMode::Normal).c_str(),
                 stdout);
    } else {
      const CLI::App* sub = nullptr;
      for (const CLI::App* s : app.get_subcommands({}))
        if (s->check_name(*topic)) sub = s;
      if (sub == nullptr) throw fb::InputError("help: " + UnknownCommand(app, *topic));
      std::fputs(sub->get_formatter()
                     ->make_help(sub, prog + " " + sub->get_name(), CLI::AppFormatMode::Normal)
                     .c_str(),
                 stdout);
    }
    *exit_code = fb::kExitOk;
  });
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
    // Controller plugins (control/plugin.h), loaded before any command runs. Each command that
    // loads controllers has its own --plugin (fb::AddPluginOption); this one takes it before
    // the command.
    app.add_option_function<std::vector<std::string>>(
           "--plugin",
           [](const std::vector<std::string>& paths) {
             auto& all = fb::PluginArguments();
             all.insert(all.end(), paths.begin(), paths.end());
           },
           "load controllers from a plugin (.so) or a folder of them, before the command (the "
           "commands that load controllers also take it after); repeatable; "
           "FORCEBENCH_PLUGINS=PATH:PATH adds more")
        ->type_name("PATH")
        ->allow_extra_args(false);  // one path per --plugin: what follows is the command's
    app.fallthrough();
    app.parse_complete_callback([] {
      fb::LoadPlugins(fb::PluginPathsFromEnvironment());
      fb::LoadPlugins(fb::PluginArguments());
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
    AddHelpCommand(app, &exit_code);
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
