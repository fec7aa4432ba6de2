// samples.csv written on a thread of its own while the trial runs. The runner's sample sink
// hands each chunk to push(), which copies its samples (about 1 MB for 4096 rows) and goes
// on; the thread formats and writes them. Formatting, mostly std::to_chars (about 35 ns a
// number, 2.4 million numbers for a 120 s HFOP trial), then overlaps the simulation instead
// of following it. At most kQueued chunks wait, so the memory stays bounded. The bytes are
// those write_samples_csv_rows writes in one thread, in the same order.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <iosfwd>
#include <mutex>
#include <thread>

#include "scenarios/trial.h"

namespace dyadsim::scenarios {

class SamplesCsvWriter {
 public:
  explicit SamplesCsvWriter(std::ostream& os);
  ~SamplesCsvWriter();  // without finish(): stops, and drops the chunks not yet written
  SamplesCsvWriter(const SamplesCsvWriter&) = delete;
  SamplesCsvWriter& operator=(const SamplesCsvWriter&) = delete;

  void push(const TrialLog& chunk);  // the header before the first chunk; rethrows a write error
  void finish();                     // every chunk written; rethrows a write error

 private:
  static constexpr std::size_t kQueued = 2;
  void run();
  void stop();

  std::ostream& os_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<TrialLog> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace dyadsim::scenarios
