#pragma once
// A one-line progress display on a terminal; silent otherwise.
#include <chrono>
#include <string>

namespace rrrt::app {

/// Redraws "label [#####.....] done/total extra" on stderr, at most 10 times
/// a second. Enabled only when stderr is a terminal and not `quiet`.
class ProgressLine {
 public:
  ProgressLine(std::string label, bool quiet);
  ~ProgressLine();
  void update(std::size_t done, std::size_t total, const std::string& extra = {});
  void finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace rrrt::app
