#include "scenarios/samples_writer.h"

#include "scenarios/trial_io.h"

#include <utility>

namespace dyadsim::scenarios {

SampleRowsWriter csv_rows(std::ostream& os) {
  return [&os](const Table& rows, bool first) {
    if (first) write_csv_header(rows, os);
    write_csv_rows(rows, os);
  };
}

SamplesWriter::SamplesWriter(SampleRowsWriter write) : write_(std::move(write)), thread_([this] { run(); }) {}

SamplesWriter::~SamplesWriter() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    queue_.clear();
  }
  stop();
}

void SamplesWriter::push(const TrialLog& chunk) {
  // Only what samples_table reads: not the events, which grow over the trial. The copy goes
  // into the storage of a chunk already written, so no new pages are touched.
  TrialLog part;
  part.topology = chunk.topology;
  part.dt = chunk.dt;
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < kQueued || error_; });
  if (error_) std::rethrow_exception(error_);
  if (!spare_.empty()) {
    part.samples = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  part.samples.assign(chunk.samples.begin(), chunk.samples.end());
  lock.lock();
  queue_.push_back(std::move(part));
  changed_.notify_all();
}

void SamplesWriter::finish() {
  stop();
  if (error_) std::rethrow_exception(error_);
}

void SamplesWriter::stop() {
  {
    const std::lock_guard lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void SamplesWriter::run() {
  for (bool first = true;; first = false) {
    TrialLog part;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || done_; });
      if (queue_.empty()) return;
      part = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();  // room for the next chunk
    try {
      write_(samples_table(part), first);
      const std::lock_guard lock(mutex_);
      spare_.push_back(std::move(part.samples));
    } catch (...) {
      const std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

}  // namespace dyadsim::scenarios
