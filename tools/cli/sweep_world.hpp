// acs-sweep's ranks (tools/README.md, "acs-sweep at scale"). Launched by mpirun or srun the
// sweep initialises MPI and its ranks share the samples; launched alone it makes no MPI call
// at all and is the one rank. Only a rank's main thread calls MPI (MPI_THREAD_FUNNELED).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sweep_sample.hpp"
#include "sweep_workers.hpp"

namespace acs::tools {

//! Called about every millisecond while a transfer waits; false abandons it (a signal: the
//! process is about to end, so the transfer is left as it is).
using Poll = std::function<bool()>;

//! How a transfer ended: done, abandoned by its Poll, or failed (MPI's words in `error`,
//! e.g. when the other rank died).
struct Transfer {
  bool done = false;
  std::string error;
};

class SweepWorld {
 public:
  //! MPI_Init_thread when a launcher's environment is present (OMPI_COMM_WORLD_SIZE,
  //! PMIX_RANK or PMI_RANK), nothing otherwise. MPI errors are returned, not fatal, so that
  //! a rank can say which samples it was waiting for and clean up before the job ends.
  SweepWorld(int& argc, char**& argv);
  SweepWorld(const SweepWorld&) = delete;
  SweepWorld& operator=(const SweepWorld&) = delete;

  bool distributed() const { return distributed_; }
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  bool root() const { return rank_ == 0; }
  //! Empty when MPI could not be started as asked.
  const std::string& error() const { return error_; }

  //! Every rank's verdict: the largest exit code any rank reached, or none if none did.
  std::optional<int> agree(std::optional<int> code) const;

  //! Rank 0's plan sent to every rank and compared there with its own: the lowest rank whose
  //! plan differs from rank 0's, or none (then every rank runs rank 0's plan).
  std::optional<int> differingRank(const std::string& plan) const;

  //! Sends records to rank 0; a rank's sends arrive in the order made.
  Transfer send(const std::vector<SampleRecord>& records, const Poll& poll) const;

  //! Ends every rank at once with `code` (MPI_Abort), for a failure one rank alone knows of,
  //! or a run interrupted with transfers pending.
  [[noreturn]] void abort(int code) const;

  //! MPI_Finalize when MPI was started; returns `code` for main.
  int finish(int code);

 private:
  bool distributed_ = false;
  int rank_ = 0;
  int ranks_ = 1;
  std::string error_;
};

//! Rank 0's receipt of the other ranks' chunks, in chunk order. A receive stays posted for
//! the next chunk of every other rank, so that they arrive side by side.
class ChunkInbox {
 public:
  explicit ChunkInbox(const Partition& partition);
  ~ChunkInbox();
  ChunkInbox(const ChunkInbox&) = delete;
  ChunkInbox& operator=(const ChunkInbox&) = delete;

  //! Chunk c, which another rank owns; chunks are taken in increasing order.
  Transfer take(std::uint64_t chunk, std::vector<SampleRecord>& records, const Poll& poll);

 private:
  struct Pending;
  void post(std::uint64_t chunk);

  Partition partition_;
  std::uint64_t posted_ = 0;  //!< chunks below this are posted (or own)
  std::vector<std::unique_ptr<Pending>> pending_;
};

}  // namespace acs::tools
