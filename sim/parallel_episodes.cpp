#include "sim/parallel_episodes.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace arplan::sim {

int episode_threads(int requested, int total) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::clamp(requested > 0 ? requested : cores, 1, std::clamp(total, 1, 256));
}

void run_episodes(const std::vector<std::unique_ptr<ScenarioRunner>>& runners, int total,
                  const EpisodeJob& job, const EpisodeProgress& progress) {
  constexpr int kChunk = 16;
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_lock;
  auto work = [&](ScenarioRunner& runner) {
    try {
      for (int first = next.fetch_add(kChunk); first < total && !failed;
           first = next.fetch_add(kChunk)) {
        const int last = std::min(total, first + kChunk);
        for (int i = first; i < last; ++i) job(runner, i);
        done.fetch_add(last - first);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> hold(error_lock);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (const auto& runner : runners) pool.emplace_back(work, std::ref(*runner));
  if (progress) {
    while (done.load() < total && !failed) {
      progress(done.load(), total);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(total, total);
}

}  // namespace arplan::sim
