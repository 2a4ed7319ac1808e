// The progress line of `mrcr sweep`: done/total, failures, elapsed time and
// an estimate of the time left, redrawn in place on stderr -- only when stderr is a terminal,
// so logs and pipes get nothing and stdout stays machine-readable.
#pragma once
#include <chrono>
#include <cstddef>
#include <string>

namespace mrcr::runner {

class ProgressLine {
 public:
  // `already_done`: runs recorded by earlier sessions (they count as done, not in the estimate).
  ProgressLine(std::string name, std::size_t total, std::size_t already_done);
  void update(std::size_t done, std::size_t failures, std::size_t running);
  void finish();  // ends the line so later messages start on their own line

  static std::string duration(double seconds);  // "1h02m", "3m05s", "42s"

 private:
  std::string name_;
  std::size_t total_, already_done_;
  bool enabled_;
  bool drawn_ = false;
  std::size_t last_done_ = 0;
  std::chrono::steady_clock::time_point last_drawn_{};
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace mrcr::runner
