// where the plot scripts (tools/plot_run.py, plot_modes.py, plot_models.py) are found, and the
// python that runs them: next to the binary or through an option, never a compiled-in path.
#ifndef HBAL_RENDER_TOOLS_DIR_H_
#define HBAL_RENDER_TOOLS_DIR_H_

#include <string>
#include <vector>

namespace hbal {

// --tools-dir DIR, else $HBAL_TOOLS_DIR, else the first of EXE/tools,
// EXE/../share/humanoid-balance/tools and EXE/../tools that holds plot_run.py (EXE: the folder
// of /proc/self/exe; build/hbal finds the copy CMake makes in build/tools, an installed
// bin/hbal share/humanoid-balance/tools). throws Error listing where it looked
std::string ToolsDir();
// the path of tools/SCRIPT; throws Error when it is not there
std::string ToolScript(const std::string& script);
// "" restores the search
void SetToolsDir(const std::string& dir);
// the argument vector that runs tools/SCRIPT ARGS... with debian's python3 (which has
// python3-matplotlib; a python earlier on PATH, e.g. pyenv's, may not), else python3 on PATH
std::vector<std::string> PythonCommand(const std::string& script,
                                       const std::vector<std::string>& args);

}  // namespace hbal

#endif  // HBAL_RENDER_TOOLS_DIR_H_
