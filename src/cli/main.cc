// forcebench: a benchmark harness for robot contact force-tracking controllers.
#include <cstdio>

#include "cli/commands.h"
#include "core/errors.h"

int main(int argc, char** argv) {
  CLI::App app{
      "forcebench: reproducible benchmarks of robot contact force-tracking controllers.\n"
      "Exit codes: 0 ok, 1 a run diverged or a check failed, 2 bad input."};
  app.require_subcommand(1);
  int exit_code = fb::kExitOk;
  fb::AddRunCommand(app, &exit_code);
  fb::AddValidateCommand(app, &exit_code);
  fb::AddListCommand(app, &exit_code);
  fb::AddBaselineCommand(app, &exit_code);
  fb::AddCheckCommand(app, &exit_code);
  fb::AddCompareCommand(app, &exit_code);
  fb::AddSweepCommand(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? fb::kExitOk : fb::kExitBadInput;
  } catch (const fb::InputError& e) {
    std::fprintf(stderr, "forcebench: error: %s\n", e.what());
    return fb::kExitBadInput;
  }
  return exit_code;
}
