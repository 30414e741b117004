#include "render/tools_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "model/util/error.h"

namespace hbal {
namespace {

constexpr const char* kMarker = "plot_run.py";  // a tools folder holds it

std::string& ChosenDir() {
  static std::string dir;
  return dir;
}

bool IsFile(const std::string& path) { return access(path.c_str(), R_OK) == 0; }

// the folder of the running binary, "" when /proc/self/exe cannot be read
std::string ExeDir() {
  std::string buffer(4096, '\0');
  const ssize_t n = readlink("/proc/self/exe", buffer.data(), buffer.size());
  if (n <= 0 || static_cast<size_t>(n) >= buffer.size()) return "";
  buffer.resize(static_cast<size_t>(n));
  const size_t slash = buffer.rfind('/');
  return slash == std::string::npos ? "" : buffer.substr(0, slash);
}

}  // namespace

void SetToolsDir(const std::string& dir) { ChosenDir() = dir; }

std::string ToolsDir() {
  if (!ChosenDir().empty()) return ChosenDir();
  const char* env = std::getenv("HBAL_TOOLS_DIR");
  if (env != nullptr && *env != '\0') return env;
  const std::string exe = ExeDir();
  if (exe.empty()) throw Error("/proc/self/exe: cannot find the binary's folder (--tools-dir)");
  std::string looked;
  for (const std::string& dir :
       {exe + "/tools", exe + "/../share/humanoid-balance/tools", exe + "/../tools"}) {
    if (IsFile(dir + "/" + kMarker)) return dir;
    looked += (looked.empty() ? "" : ", ") + dir;
  }
  throw Error("the plot scripts are not in " + looked +
              " (give their folder with --tools-dir or HBAL_TOOLS_DIR)");
}

std::string ToolScript(const std::string& script) {
  const std::string path = ToolsDir() + "/" + script;
  if (!IsFile(path)) throw Error(path + ": no such plot script (--tools-dir, HBAL_TOOLS_DIR)");
  return path;
}

std::vector<std::string> PythonCommand(const std::string& script,
                                       const std::vector<std::string>& args) {
  std::vector<std::string> argv = {IsFile("/usr/bin/python3") ? "/usr/bin/python3" : "python3",
                                   ToolScript(script)};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

}  // namespace hbal
