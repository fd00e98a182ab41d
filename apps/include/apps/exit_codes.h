#pragma once
#include <functional>

namespace apps {

// What `nodsim` exits with; CI scripts and the scenario tests rely on these.
enum ExitCode : int {
  kPassed = 0,        // ran, and every check held
  kFailed = 1,        // ran, and a check failed
  kBadInput = 2,      // a file or flag could not be used (the message says where)
  kInternalError = 3,  // a bug in nodsim
  kAborted = 4         // cut short: the stack process stopped answering (--ros; outputs written, summary.json "aborted")
};

// Runs a command and returns its exit code; a config::LoadError is bad input
// ("nodsim: error: ..." on stderr), any other exception an internal error.
// main() and a sweep's forked runs exit alike through it.
int exit_code_of(const std::function<int()>& command);

}  // namespace apps
