#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace intervote::experiment {

enum class ProgressStyle {
  automatic,  // bar when the stream is std::cerr and standard error is a terminal, else lines
  bar,        // one line redrawn with '\r': a bar, the count and an ETA
  lines,      // one line at each 10%, for logs and schedulers' output files
  none,
};

// Progress of `total` runs on a stream. Not thread-safe: the runner's writer thread drives it.
class Progress {
 public:
  Progress(std::ostream& out, std::size_t total, ProgressStyle style = ProgressStyle::automatic,
           std::string label = "experiment");
  void advance(std::size_t done = 1);
  void finish();  // ends the bar's line; idempotent

  ProgressStyle style() const { return style_; }

 private:
  void draw_bar(bool force);

  std::ostream& out_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t next_tenth_ = 1;
  ProgressStyle style_;
  std::string label_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_draw_{};
  bool finished_ = false;
};

// "1:05" or "2:03:07" for a number of seconds.
std::string format_duration(double seconds);

}  // namespace intervote::experiment
