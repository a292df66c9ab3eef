// The local engine: worker threads, each running one cell at a time.
#include "rrrt/bench/engine.h"
#include "rrrt/progress.h"

#include <atomic>
#include <mutex>
#include <thread>

namespace rrrt::app {

void run_local(const std::string& exe, const std::filesystem::path& dir, const BenchPlan& plan,
               const std::vector<std::size_t>& cells, int jobs, bool quiet) {
  std::atomic<std::size_t> next{0}, done{0}, solved{0};
  std::mutex progress_mutex;
  ProgressLine progress("bench", quiet);
  auto worker = [&] {
    for (std::size_t k = next++; k < cells.size(); k = next++) {
      const BenchRun r = run_cell(exe, dir, plan, cells[k]);
      solved += r.solved ? 1 : 0;
      const std::size_t finished = ++done;
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress.update(finished, cells.size(), std::to_string(solved.load()) + " solved");
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < jobs; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.finish();
}

}  // namespace rrrt::app
