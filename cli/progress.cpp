#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace uavcover::cli {

ProgressPrinter::ProgressPrinter(std::string label, Score total_score, bool enabled)
    : label_(std::move(label)),
      total_score_(total_score),
      enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_(start_) {}

ProgressPrinter::~ProgressPrinter() { finish(); }

void ProgressPrinter::emit(const std::string& line) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  const auto interval = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
  if (printed_ && now - last_ < interval) return;
  last_ = now;
  printed_ = true;
  if (terminal_) {
    std::cerr << '\r' << line << "\033[K" << std::flush;
  } else {
    std::cerr << line << '\n' << std::flush;
  }
}

void ProgressPrinter::update(const Progress& progress) {
  std::ostringstream line;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  line << label_ << ": ";
  if (!progress.stage.empty()) line << progress.stage << ' ';
  line << "iteration " << progress.iteration;
  if (progress.total_iterations > 0) line << '/' << progress.total_iterations;
  line << "  best " << progress.best_score;
  if (total_score_ > 0) {
    char pct[32];
    std::snprintf(pct, sizeof pct, " (%.1f%%)", 100.0 * static_cast<double>(progress.best_score) /
                                                     static_cast<double>(total_score_));
    line << pct;
  }
  char rest[96];
  std::snprintf(rest, sizeof rest, "  distance %.2f", progress.best_distance);
  line << rest;
  if (progress.bound) {
    std::snprintf(rest, sizeof rest, "  bound %.2f", *progress.bound);
    line << rest;
  }
  std::snprintf(rest, sizeof rest, "  %.1fs", elapsed);
  line << rest;
  emit(line.str());
}

void ProgressPrinter::count(long long done, long long total, const std::string& what) {
  std::ostringstream line;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const int width = 30;
  const int filled = total > 0 ? static_cast<int>(width * done / total) : 0;
  line << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
       << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done << '/' << total;
  char rest[64];
  std::snprintf(rest, sizeof rest, "  %.0fs", elapsed);
  line << rest;
  if (!what.empty()) line << "  " << what;
  emit(line.str());
}

void ProgressPrinter::finish() {
  if (printed_ && terminal_) std::cerr << '\n' << std::flush;
  printed_ = false;
}

ProgressCallback ProgressPrinter::callback() {
  if (!enabled_) return {};
  return [this](const Progress& progress) { update(progress); };
}

}  // namespace uavcover::cli
