#include "sweep_workers.hpp"

#include <algorithm>

namespace acs::tools {

std::uint64_t Partition::chunkFor(std::uint64_t total, int ranks) {
  constexpr std::uint64_t kChunksPerRank = 8;
  constexpr std::uint64_t kLargestChunk = 256;
  const std::uint64_t share = kChunksPerRank * static_cast<std::uint64_t>(ranks);
  return std::clamp<std::uint64_t>((total + share - 1) / share, 1, kLargestChunk);
}

std::uint64_t Partition::chunkSize(std::uint64_t c) const {
  return std::min(chunk, total - c * chunk);
}

std::uint64_t Partition::ownCount() const {
  const auto r = static_cast<std::uint64_t>(rank);
  const auto n = static_cast<std::uint64_t>(ranks);
  if (r >= chunks()) {
    return 0;
  }
  const std::uint64_t own_chunks = (chunks() - 1 - r) / n + 1;
  const std::uint64_t last = r + (own_chunks - 1) * n;
  return (own_chunks - 1) * chunk + chunkSize(last);
}

std::uint64_t Partition::ownIndex(std::uint64_t p) const {
  const std::uint64_t c =
      static_cast<std::uint64_t>(rank) + (p / chunk) * static_cast<std::uint64_t>(ranks);
  return c * chunk + p % chunk;
}

LocalRunner::LocalRunner(const SweepPlan& plan, const Partition& partition, unsigned jobs)
    : plan_(plan), partition_(partition), own_count_(partition.ownCount()) {
  // Two chunks ahead lets a rank compute the next chunk while the last one is sent.
  const std::size_t window = std::max<std::uint64_t>(2 * partition.chunk, 4ULL * jobs);
  ring_.resize(window);
  ready_.assign(window, 0);
  for (unsigned i = 0; i < jobs; ++i) {
    workers_.emplace_back(&LocalRunner::work, this);
  }
}

LocalRunner::~LocalRunner() {
  stop();
  for (std::thread& w : workers_) {
    w.join();
  }
}

void LocalRunner::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  slot_freed_.notify_all();
}

void LocalRunner::work() {
  SampleRunner runner(plan_);
  const std::uint64_t window = ring_.size();
  for (;;) {
    std::uint64_t p = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      slot_freed_.wait(lock, [&] {
        return stopping_ || next_job_ >= own_count_ || next_job_ < consumed_ + window;
      });
      if (stopping_ || next_job_ >= own_count_) {
        return;
      }
      p = next_job_++;
    }
    const SampleRecord record = runner.run(partition_.ownIndex(p));
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      ring_[p % window] = record;
      ready_[p % window] = 1;
    }
    record_ready_.notify_all();
  }
}

bool LocalRunner::next(SampleRecord& record, std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::size_t slot = consumed_ % ring_.size();
  if (!record_ready_.wait_for(lock, wait, [&] { return ready_[slot] != 0; })) {
    return false;
  }
  record = ring_[slot];
  ready_[slot] = 0;
  ++consumed_;
  lock.unlock();
  slot_freed_.notify_all();
  return true;
}

}  // namespace acs::tools
