// the one line a failed command prints: CLI11's parse errors made into `hbal: error: ...` lines.
#ifndef HBAL_CLI_CLI_ERRORS_H_
#define HBAL_CLI_CLI_ERRORS_H_

#include <string>

#include <CLI/CLI.hpp>

namespace hbal {

// message on one line (newlines become spaces), its middle elided past 600 characters (a path
// over PATH_MAX is named by its two ends)
std::string OneLine(const std::string& message);

// --help and -h: the help on stdout, 0. any other parse error: one line `hbal: error: COMMAND:
// message` on stderr naming the option, argument or value (an unknown command by name), 1
int ReportParseError(const CLI::App& app, const CLI::ParseError& error, int argc, char** argv);

}  // namespace hbal

#endif  // HBAL_CLI_CLI_ERRORS_H_
