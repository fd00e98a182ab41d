#pragma once

namespace apps {

// What `nodsim` exits with; CI scripts and the scenario tests rely on these.
enum ExitCode : int {
  kPassed = 0,        // ran, and every check held
  kFailed = 1,        // ran, and a check failed
  kBadInput = 2,      // a file or flag could not be used (the message says where)
  kInternalError = 3  // a bug in nodsim
};

}  // namespace apps
