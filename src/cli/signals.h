// SIGINT, SIGTERM and SIGHUP end a run cleanly: the running children stopped, every registered
// temporary removed, exit 130 / 143 / 129 (128 + the signal). a folder's lock ends with the
// process.
#ifndef HBAL_CLI_SIGNALS_H_
#define HBAL_CLI_SIGNALS_H_

namespace hbal {

// installs the handler for SIGINT and SIGTERM (also when started with them ignored, as a
// background job of a script is) and SIGHUP (unless ignored: nohup); call once, from the main
// thread
void InstallSignalHandlers();

}  // namespace hbal

#endif  // HBAL_CLI_SIGNALS_H_
