#include "cli/cli_errors.h"

#include <cctype>
#include <cstdio>

namespace hbal {
namespace {

constexpr size_t kMaxMessage = 600;

std::string CommandList(const CLI::App& app) {
  std::string list;
  for (const CLI::App* command : app.get_subcommands({})) {
    list += (list.empty() ? "" : ", ") + command->get_name();
  }
  return list;
}

// what went wrong, naming what the user typed
std::string Describe(const CLI::App& app, const CLI::ParseError& error, int argc, char** argv) {
  std::string message = error.what();
  if (error.get_name() == "RequiredError" && message == "A subcommand is required") {
    // require_subcommand(1) reports a word that is no command as a missing command
    if (argc < 2) return "no command given; the commands: " + CommandList(app) + " (hbal --help)";
    const std::string word = argv[1];
    return (word[0] == '-' ? "unknown option '" : "unknown command '") + word +
           "'; the commands: " + CommandList(app);
  }
  if (!message.empty()) message[0] = static_cast<char>(std::tolower(message[0]));
  // the command whose arguments were being read
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  if (!parsed.empty()) message = parsed.back()->get_name() + ": " + message;
  return message;
}

}  // namespace

std::string OneLine(const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  if (line.size() <= kMaxMessage) return line;
  const size_t head = kMaxMessage / 3, tail = kMaxMessage - head;
  return line.substr(0, head) + " ... " + line.substr(line.size() - tail);
}

int ReportParseError(const CLI::App& app, const CLI::ParseError& error, int argc, char** argv) {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(error);
  std::fprintf(stderr, "hbal: error: %s\n", OneLine(Describe(app, error, argc, argv)).c_str());
  return 1;
}

}  // namespace hbal
