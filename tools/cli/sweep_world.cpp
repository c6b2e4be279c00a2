#include "sweep_world.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iterator>
#include <string>
#include <thread>

namespace acs::tools {

namespace {

constexpr int kRecordsTag = 1;

bool launchedByMpi() {
  const char* const names[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"};
  return std::any_of(std::begin(names), std::end(names),
                     [](const char* name) { return std::getenv(name) != nullptr; });
}

// MPI's words for an error code.
std::string mpiError(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  return std::string(text, static_cast<std::size_t>(length));
}

// Tests instead of blocking, so a rank's main thread sleeps rather than spins beside its
// workers, and notices a signal.
Transfer wait(MPI_Request& request, const Poll& poll) {
  for (;;) {
    int done = 0;
    if (const int rc = MPI_Test(&request, &done, MPI_STATUS_IGNORE); rc != MPI_SUCCESS) {
      return Transfer{false, mpiError(rc)};
    }
    if (done != 0) {
      return Transfer{true, {}};
    }
    if (!poll()) {
      return Transfer{};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

int byteCount(std::size_t records) {
  // A chunk is at most 256 records of a few hundred bytes: far below INT_MAX.
  return static_cast<int>(records * sizeof(SampleRecord));
}

}  // namespace

SweepWorld::SweepWorld(int& argc, char**& argv) {
  if (!launchedByMpi()) {
    return;
  }
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    error_ = "MPI_Init_thread failed";
    return;
  }
  distributed_ = true;
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  if (provided < MPI_THREAD_FUNNELED) {
    error_ = "this MPI library does not allow threads beside MPI (MPI_THREAD_FUNNELED)";
  }
}

std::optional<int> SweepWorld::agree(std::optional<int> code) const {
  if (!distributed_) {
    return code;
  }
  const int mine = code.value_or(-1);
  int worst = -1;
  MPI_Allreduce(&mine, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst < 0 ? std::nullopt : std::optional<int>(worst);
}

std::optional<int> SweepWorld::differingRank(const std::string& plan) const {
  if (!distributed_) {
    return std::nullopt;
  }
  // A plan is a command line of some hundred bytes: its length fits an int.
  int length = static_cast<int>(plan.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string root_plan = root() ? plan : std::string(static_cast<std::size_t>(length), '\0');
  MPI_Bcast(root_plan.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  const int mine = root_plan == plan ? ranks_ : rank_;
  int lowest = ranks_;
  MPI_Allreduce(&mine, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return lowest < ranks_ ? std::optional<int>(lowest) : std::nullopt;
}

Transfer SweepWorld::send(const std::vector<SampleRecord>& records, const Poll& poll) const {
  MPI_Request request = MPI_REQUEST_NULL;
  if (const int rc = MPI_Isend(records.data(), byteCount(records.size()), MPI_BYTE, 0, kRecordsTag,
                               MPI_COMM_WORLD, &request);
      rc != MPI_SUCCESS) {
    return Transfer{false, mpiError(rc)};
  }
  return wait(request, poll);
}

void SweepWorld::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);  // MPI_Abort does not return; this satisfies [[noreturn]]
}

int SweepWorld::finish(int code) {
  if (distributed_) {
    MPI_Finalize();
    distributed_ = false;
  }
  return code;
}

struct ChunkInbox::Pending {
  std::uint64_t chunk = 0;
  std::vector<SampleRecord> records;
  MPI_Request request = MPI_REQUEST_NULL;
};

ChunkInbox::ChunkInbox(const Partition& partition) : partition_(partition) {}

ChunkInbox::~ChunkInbox() {
  // Receives are still posted only when the run was interrupted and the job is being ended:
  // cancelling one that a dead rank was filling can end this process inside MPI before it
  // reports, and MPI may still write into the buffer, so both are left to the process's end.
  for (std::unique_ptr<Pending>& p : pending_) {
    static_cast<void>(p.release());
  }
}

void ChunkInbox::post(std::uint64_t chunk) {
  auto p = std::make_unique<Pending>();
  p->chunk = chunk;
  p->records.resize(partition_.chunkSize(chunk));
  // Messages from one rank match posted receives in order, and each rank sends in chunk order.
  MPI_Irecv(p->records.data(), byteCount(p->records.size()), MPI_BYTE, partition_.owner(chunk),
            kRecordsTag, MPI_COMM_WORLD, &p->request);
  pending_.push_back(std::move(p));
}

Transfer ChunkInbox::take(std::uint64_t chunk, std::vector<SampleRecord>& records,
                          const Poll& poll) {
  const std::uint64_t horizon =
      std::min(partition_.chunks(), chunk + static_cast<std::uint64_t>(partition_.ranks));
  for (posted_ = std::max(posted_, chunk); posted_ < horizon; ++posted_) {
    if (partition_.owner(posted_) != 0) {
      post(posted_);
    }
  }
  Pending& head = *pending_.front();
  const Transfer t = wait(head.request, poll);
  if (t.done) {
    records = std::move(head.records);
    pending_.erase(pending_.begin());
  }
  return t;
}

}  // namespace acs::tools
