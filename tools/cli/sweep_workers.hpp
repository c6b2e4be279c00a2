// acs-sweep's split of the samples over ranks and threads (tools/README.md, "acs-sweep at
// scale"): the indices in chunks dealt round-robin to the ranks, and on each rank a pool of
// threads that hands its records back in index order, holding a bounded number of them.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "sweep_sample.hpp"

namespace acs::tools {

//! Chunk c (samples c·chunk … , the last one short) belongs to rank c mod ranks.
struct Partition {
  std::uint64_t total = 0;
  std::uint64_t chunk = 1;
  int rank = 0;
  int ranks = 1;

  //! A chunk size that gives every rank several chunks (balance) but not tiny messages.
  static std::uint64_t chunkFor(std::uint64_t total, int ranks);

  std::uint64_t chunks() const { return (total + chunk - 1) / chunk; }
  int owner(std::uint64_t c) const {
    return static_cast<int>(c % static_cast<std::uint64_t>(ranks));
  }
  std::uint64_t chunkSize(std::uint64_t c) const;
  //! How many samples this rank runs.
  std::uint64_t ownCount() const;
  //! The sample index of this rank's p-th sample (from 0), in increasing order.
  std::uint64_t ownIndex(std::uint64_t p) const;
};

//! Runs this rank's samples on `jobs` threads; next() gives their records in order. Workers
//! stay at most `window` samples ahead of the consumer, so memory does not grow with the sweep.
class LocalRunner {
 public:
  LocalRunner(const SweepPlan& plan, const Partition& partition, unsigned jobs);
  ~LocalRunner();  //!< stops and joins the workers
  LocalRunner(const LocalRunner&) = delete;
  LocalRunner& operator=(const LocalRunner&) = delete;

  //! The next record in order, waiting at most `wait`; false if it is not ready by then.
  bool next(SampleRecord& record, std::chrono::milliseconds wait);

  //! Workers finish the sample they are on and take no more.
  void stop();

 private:
  void work();

  const SweepPlan& plan_;
  Partition partition_;
  std::uint64_t own_count_;
  std::vector<SampleRecord> ring_;
  std::vector<char> ready_;
  std::uint64_t next_job_ = 0;  //!< under mutex_
  std::uint64_t consumed_ = 0;  //!< under mutex_
  bool stopping_ = false;       //!< under mutex_
  std::mutex mutex_;
  std::condition_variable slot_freed_;
  std::condition_variable record_ready_;
  std::vector<std::thread> workers_;
};

}  // namespace acs::tools
