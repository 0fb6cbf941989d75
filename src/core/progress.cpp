#include "seaload/core/progress.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace seaload {

static bool quiet_flag = false;

void Progress::set_quiet(bool quiet) { quiet_flag = quiet; }
bool Progress::enabled() { return !quiet_flag && isatty(fileno(stderr)); }

Progress::Progress(std::string what, int total) : what_(std::move(what)), total_(total) {}
Progress::~Progress() { finish(); }

void Progress::step(int n) {
  done_ += n;
  if (enabled()) std::fprintf(stderr, "\r%s: %d/%d", what_.c_str(), done_, total_);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (enabled() && done_ > 0) std::fprintf(stderr, "\n");
}

static spdlog::logger& logger() {
  static auto log = [] {
    auto l = spdlog::stderr_color_mt("seaload");
    l->set_pattern("%^%l%$: %v");
    return l;
  }();
  return *log;
}

void log_warning(const std::string& message) { logger().warn(message); }
void log_info(const std::string& message) {
  if (!quiet_flag) logger().info(message);
}

}  // namespace seaload
