#include "planning/planners/path_shortcut.h"

namespace rrrt::planning {

std::vector<geometry::Pose> shortcut_path(std::vector<geometry::Pose> path, LocalPlanner& local, Rng& rng,
                                          std::size_t attempts, ShortcutStats* stats, const Termination* stop,
                                          const Progress* progress) {
  ShortcutStats local_stats;
  for (std::size_t k = 0; k < attempts && path.size() > 2; ++k) {
    if (stop != nullptr && progress != nullptr && (*stop)(*progress)) break;
    ++local_stats.attempts;
    // i in [0, n-3], j in [i+2, n-1].
    const std::size_t n = path.size();
    const std::size_t i = static_cast<std::size_t>(rng.uniform_int(n - 2));
    const std::size_t j = i + 2 + static_cast<std::size_t>(rng.uniform_int(n - i - 2));
    const Certification c = local.certify(path[i], path[j], stop, progress);
    if (c.outcome != CertificationOutcome::Certified) continue;
    path.erase(path.begin() + static_cast<std::ptrdiff_t>(i + 1), path.begin() + static_cast<std::ptrdiff_t>(j));
    ++local_stats.accepted;
  }
  if (stats != nullptr) *stats = local_stats;
  return path;
}

}  // namespace rrrt::planning
