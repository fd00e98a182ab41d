// nodsim report: the HTML report is written by report/nodsim_report.py with
// Debian's matplotlib (plots by a well-kept tool, not drawn by hand); this
// command only finds the interpreter and the script and hands over.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/exit_codes.h"

namespace apps {

int report_command(const ReportOptions& options) {
  // Debian's interpreter, where python3-matplotlib is installed; a python3
  // earlier on PATH (pyenv, a venv) would not see it.
  const char* from_env = std::getenv("NODSIM_PYTHON");
  const std::string python = from_env != nullptr && *from_env != '\0' ? from_env : "/usr/bin/python3";
  const char* script_env = std::getenv("NODSIM_REPORT_SCRIPT");
  const std::string script = script_env != nullptr && *script_env != '\0' ? script_env : NODSIM_REPORT_SCRIPT;
  if (!std::filesystem::exists(script)) {
    std::cerr << "nodsim: internal error: the report script " << script << " is missing (NODSIM_REPORT_SCRIPT names another)\n";
    return kInternalError;
  }
  std::vector<std::string> args = {python, script, options.dir, "--out", options.out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(python.c_str(), argv.data());
  std::cerr << "nodsim: internal error: cannot start " << python << " (" << std::strerror(errno)
            << "); nodsim report needs Debian's python3 with python3-matplotlib (scripts/setup installs them), or NODSIM_PYTHON\n";
  return kInternalError;
}

}  // namespace apps
