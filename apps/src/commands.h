#pragma once
#include <string>
#include <vector>

namespace apps {

struct InspectOptions {
  std::string file;
  std::vector<std::string> package_path;
};
int inspect_command(const InspectOptions& options);

struct RunOptions {
  std::string scenario;
  std::string out_dir;
  std::vector<std::string> package_path;
  bool step_hashes = false;  // also write step_hashes.txt, one hash per physics step
  int threads = 2;           // ray-casting threads; outputs do not depend on it
};
int run_command(const RunOptions& options);

}  // namespace apps
