#include "scenarios/samples_writer.h"

#include "scenarios/trial_io.h"

namespace dyadsim::scenarios {

SamplesCsvWriter::SamplesCsvWriter(std::ostream& os) : os_(os), thread_([this] { run(); }) {}

SamplesCsvWriter::~SamplesCsvWriter() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    queue_.clear();
  }
  stop();
}

void SamplesCsvWriter::push(const TrialLog& chunk) {
  // Only what samples_table reads: not the events, which grow over the trial.
  TrialLog part;
  part.topology = chunk.topology;
  part.dt = chunk.dt;
  part.samples = chunk.samples;
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < kQueued || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(part));
  changed_.notify_all();
}

void SamplesCsvWriter::finish() {
  stop();
  if (error_) std::rethrow_exception(error_);
}

void SamplesCsvWriter::stop() {
  {
    const std::lock_guard lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void SamplesCsvWriter::run() {
  for (bool header = true;; header = false) {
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
      write_samples_csv_rows(part, os_, header);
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
