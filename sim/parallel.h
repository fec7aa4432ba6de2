// parallel_for: calls f(i) for i in [0, n), `jobs` at a time on a shared counter. Each
// call must depend only on i (results go into slots indexed by i), so the outcome is the
// same for any jobs. An exception from f is rethrown after all workers stop: the one of
// the smallest i, whatever the schedule.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace dyadsim::sim {

inline void parallel_for(size_t n, int jobs, const std::function<void(size_t)>& f) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < n; i = next++) {
      try {
        f(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const size_t threads = std::min(n, static_cast<size_t>(std::max(1, jobs)));
  for (size_t j = 1; j < threads; ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace dyadsim::sim
