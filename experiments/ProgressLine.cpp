// The sweep's progress line on a terminal (see ProgressLine.hpp).
#include "experiments/ProgressLine.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace mrcr::runner {

ProgressLine::ProgressLine(std::string name, std::size_t total, std::size_t already_done)
    : name_(std::move(name)), total_(total), already_done_(already_done), enabled_(::isatty(STDERR_FILENO) == 1) {}

std::string ProgressLine::duration(double seconds) {
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

void ProgressLine::update(std::size_t done, std::size_t failures, std::size_t running) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  // The supervisor wakes every 50 ms; redraw on news, else about once a second for the clock.
  if (drawn_ && done == last_done_ && now - last_drawn_ < std::chrono::seconds(1)) return;
  last_done_ = done;
  last_drawn_ = now;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const std::size_t ran = done - already_done_;
  std::string left = "?";
  // Appended, not `"~" + std::string&&`: that trips GCC 12's false -Wrestrict (GCC bug 105651).
  if (ran > 0) {
    left.assign(1, '~');
    left += duration(elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done));
  }
  std::fprintf(stderr, "\r\033[K%s: %zu/%zu runs, %zu failed, %zu running, %s elapsed, %s left", name_.c_str(), done,
               total_, failures, running, duration(elapsed).c_str(), left.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace mrcr::runner
