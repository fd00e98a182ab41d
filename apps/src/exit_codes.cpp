#include "apps/exit_codes.h"

#include <exception>
#include <iostream>

#include "config/load_error.h"
#include "rosio/ros_error.h"

namespace apps {

int exit_code_of(const std::function<int()>& command) {
  try {
    return command();
  } catch (const config::LoadError& e) {
    std::cerr << "nodsim: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const rosio::RosError& e) {
    std::cerr << "nodsim: error: " << e.what() << "\n";
    return kAborted;
  } catch (const std::exception& e) {
    std::cerr << "nodsim: internal error: " << e.what() << "\n";
    return kInternalError;
  }
}

}  // namespace apps
