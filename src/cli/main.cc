// hbal: derive reduced models of a humanoid, balance it, and run scenarios.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cli/check_command.h"
#include "cli/cli_errors.h"
#include "cli/derive_command.h"
#include "cli/info_command.h"
#include "cli/limit_command.h"
#include "cli/modes_command.h"
#include "cli/options.h"
#include "cli/robot_command.h"
#include "cli/run_command.h"
#include "cli/signals.h"
#include "cli/study_command.h"
#include "cli/sweep_command.h"
#include "model/util/error.h"

int main(int argc, char** argv) {
  CLI::App app{"hbal: simplified dynamics and balance control of humanoid robots (Yamane)"};
  app.require_subcommand(1);
  hbal::AddInfoCommand(app);
  hbal::AddDeriveCommand(app);
  hbal::AddModesCommand(app);
  hbal::AddRobotCommand(app);
  int exit_code = 0;
  hbal::AddRunCommand(app, &exit_code);
  hbal::AddCheckCommand(app, &exit_code);
  hbal::AddSweepCommand(app, &exit_code);
  hbal::AddLimitCommand(app, &exit_code);
  hbal::AddStudyCommand(app, &exit_code);
  hbal::AddToolsDirOption(app);  // run, check and modes draw with tools/*.py
  hbal::CheckSetOptions(app);
  hbal::InstallSignalHandlers();  // INT, TERM, HUP: children stopped, temporaries removed
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return hbal::ReportParseError(app, e, argc, argv);  // --help: 0; else one line, 1
  } catch (const hbal::Error& e) {
    std::fprintf(stderr, "hbal: error: %s\n", hbal::OneLine(e.what()).c_str());
    return 1;
  } catch (const std::exception& e) {
    // a bug, not bad input: every bad input is an hbal::Error
    std::fprintf(stderr, "hbal: internal error: %s\n", hbal::OneLine(e.what()).c_str());
    return 2;
  }
  return exit_code;
}
