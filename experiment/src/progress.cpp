#include "intervote/experiment/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace intervote::experiment {

namespace {
constexpr int kBarWidth = 30;
constexpr auto kRedrawEvery = std::chrono::milliseconds(100);

ProgressStyle resolve(const std::ostream& out, ProgressStyle style) {
  if (style != ProgressStyle::automatic) return style;
  return &out == &std::cerr && isatty(STDERR_FILENO) ? ProgressStyle::bar : ProgressStyle::lines;
}
}  // namespace

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto total = static_cast<long long>(std::llround(seconds));
  const long long h = total / 3600, m = total / 60 % 60, s = total % 60;
  char text[32];
  if (h > 0)
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", h, m, s);
  else
    std::snprintf(text, sizeof text, "%lld:%02lld", m, s);
  return text;
}

Progress::Progress(std::ostream& out, std::size_t total, ProgressStyle style, std::string label)
    : out_(out), total_(total), style_(resolve(out, style)), label_(std::move(label)) {
  if (style_ == ProgressStyle::bar && total_ > 0) draw_bar(true);
}

void Progress::advance(std::size_t done) {
  done_ += done;
  if (done_ > total_) done_ = total_;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (style_ == ProgressStyle::bar) {
    draw_bar(done_ == total_);
  } else if (style_ == ProgressStyle::lines && total_ > 0) {
    // A line each time a tenth is crossed (several tenths at once give one line).
    const std::size_t tenth = done_ * 10 / total_;
    if (tenth >= next_tenth_) {
      next_tenth_ = tenth + 1;
      const double eta = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
      out_ << label_ << ": " << done_ * 100 / total_ << "% (" << done_ << '/' << total_
           << " runs), " << format_duration(elapsed) << " elapsed, ETA " << format_duration(eta)
           << '\n'
           << std::flush;
    }
  }
}

void Progress::draw_bar(bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_draw_ < kRedrawEvery) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double share = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(share * kBarWidth);
  std::ostringstream line;
  line << '\r' << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
       << std::string(static_cast<std::size_t>(kBarWidth - filled), '.') << "] " << done_ << '/'
       << total_ << ' ';
  if (done_ == 0)
    line << "ETA ?";
  else if (done_ < total_)
    line << "ETA " << format_duration(elapsed / share - elapsed);
  else
    line << "in " << format_duration(elapsed);
  line << "\x1b[K";  // clear what a longer previous line left
  out_ << line.str() << std::flush;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (style_ == ProgressStyle::bar && total_ > 0) {
    draw_bar(true);
    out_ << '\n' << std::flush;
  }
}

}  // namespace intervote::experiment
