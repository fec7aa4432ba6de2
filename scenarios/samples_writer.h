// A trial's samples written on a thread of their own while the trial runs. The runner's
// sample sink hands each chunk to push(), which copies its samples (about 1 MB for 4096
// rows) and goes on; the thread makes the chunk's samples_table and gives it to the
// format's writer: CSV rows (csv_rows below) or samples.h5's datasets (apps/samples_h5.h).
// The writing, for CSV mostly std::to_chars (about 35 ns a number, 2.4 million numbers for
// a 120 s HFOP trial), then overlaps the simulation instead of following it. At most
// kQueued chunks wait, so the memory stays bounded. The chunks reach the format in order,
// so the file is the one a single thread writes.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <thread>
#include <vector>

#include "scenarios/table.h"
#include "scenarios/trial.h"

namespace dyadsim::scenarios {

// Writes one chunk's rows; `first` for the trial's first chunk (a CSV writes its header).
using SampleRowsWriter = std::function<void(const Table& rows, bool first)>;

// samples.csv's rows into `os`, the header before the first chunk.
SampleRowsWriter csv_rows(std::ostream& os);

class SamplesWriter {
 public:
  explicit SamplesWriter(SampleRowsWriter write);
  ~SamplesWriter();  // without finish(): stops, and drops the chunks not yet written
  SamplesWriter(const SamplesWriter&) = delete;
  SamplesWriter& operator=(const SamplesWriter&) = delete;

  void push(const TrialLog& chunk);  // rethrows an error of the writing
  void finish();                     // every chunk written; rethrows an error of the writing

 private:
  static constexpr std::size_t kQueued = 2;
  void run();
  void stop();

  SampleRowsWriter write_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<TrialLog> queue_;
  std::vector<std::vector<TrialSample>> spare_;  // written chunks' storage, for the next ones
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace dyadsim::scenarios
