#pragma once
// Progress of a sweep: a bar on a terminal, a line per finished run
// otherwise (CI logs). Reads the wall clock: apps/ is where that may be.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

namespace apps {

class Progress {
 public:
  Progress(std::size_t total, std::size_t done) : total_(total), done_(done), resumed_(done), tty_(isatty(STDOUT_FILENO) != 0) {}
  void finished(const std::string& outcome) {
    ++done_;
    failed_ += outcome == "failed" ? 1 : 0;
    errors_ += outcome == "error" ? 1 : 0;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_ - resumed_) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
    char line[160];
    std::snprintf(line, sizeof line, "sweep: %zu/%zu done, %zu failed, %zu errors, %.2f runs/s, ETA %.0f s", done_, total_, failed_,
                  errors_, rate, eta);
    if (tty_) {
      const int width = 30;
      const int filled = static_cast<int>(width * static_cast<double>(done_) / static_cast<double>(std::max<std::size_t>(total_, 1)));
      std::cout << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << line << std::flush;
      if (done_ == total_) std::cout << "\n";
    } else {
      std::cout << line << "\n" << std::flush;
    }
  }

 private:
  std::size_t total_, done_, resumed_, failed_ = 0, errors_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};


}  // namespace apps
