// auvtune built with MPI: the ranks of an mpirun job, the two back ends of Evaluate() on them (the
// campaign's runs handed out by rank 0; the tune search's scenarios shared out over a group of
// ranks) and the tune search's starts on groups of ranks. What crosses between ranks is the
// binary form of the field tables (io/field_bytes.hpp): run records and start results.
//
// Rank 0 keeps the work counter and the rows: its main thread answers requests and receives rows
// (the only thread that calls MPI: MPI_THREAD_FUNNELED), while its `jobs` threads take runs one at
// a time like any worker. Every other rank asks for a chunk of runs (its thread count), runs them
// on its threads, sends the rows back and asks again, until rank 0 answers with an empty chunk.
// Rows carry their run index and are handed on in run order, so the rows, and everything computed
// from them, are the same for any number of ranks and threads.

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "auv/io/field_bytes.hpp"
#include "auv/parallel.hpp"
#include "cluster.hpp"

namespace auv::app {
namespace {

Cluster g_cluster;
bool g_started = false;
// the ranks that share the evaluations of `tune`: all of them, or, while the independent starts
// run, the group of the rank's start
MPI_Comm g_eval = MPI_COMM_WORLD;

constexpr int kTagRequest = 1;  // worker -> root: give me runs
constexpr int kTagAssign = 2;   // root -> worker: [begin, end); empty: stop
constexpr int kTagRows = 3;     // worker -> root: packed rows
constexpr int kTagError = 4;    // worker -> root: a run failed (the message)

// launched as a rank of an MPI job (OpenMPI's mpirun, a PMI or PMIx launcher such as srun)
bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

// records as bytes, one after the other, and back
std::string Bytes(std::vector<eval::RunRecord>* records) {
  std::string out;
  for (eval::RunRecord& r : *records) io::AppendBytes(r, &out);
  return out;
}
std::vector<eval::RunRecord> Records(const std::string& bytes) {
  std::vector<eval::RunRecord> out;
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  while (p < end) {
    out.emplace_back();
    io::ReadBytes(&p, end, &out.back());
  }
  return out;
}

[[noreturn]] void Abort(const std::string& message) {
  std::cerr << "auvtune: error: " << message << "\n" << std::flush;
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::exit(1);
}

void Worker(int threads, const std::function<eval::RunRecord(long)>& run) {
  while (true) {
    long request = 0;
    MPI_Send(&request, 1, MPI_LONG, 0, kTagRequest, MPI_COMM_WORLD);
    long range[2];
    MPI_Recv(range, 2, MPI_LONG, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (range[0] >= range[1]) return;
    const int n = static_cast<int>(range[1] - range[0]);
    std::vector<eval::RunRecord> records(static_cast<std::size_t>(n));
    try {
      ParallelFor(n, threads, [&](int i) { records[static_cast<std::size_t>(i)] = run(range[0] + i); });
    } catch (const std::exception& e) {
      const std::string text = "rank " + std::to_string(g_cluster.rank) + ": " + e.what();
      MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kTagError, MPI_COMM_WORLD);
      // rank 0 ends the job
      MPI_Recv(range, 2, MPI_LONG, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::exit(1);
    }
    const std::string bytes = Bytes(&records);
    MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, 0, kTagRows, MPI_COMM_WORLD);
  }
}

void Root(long first,
          long count,
          int threads,
          const std::function<eval::RunRecord(long)>& run,
          const std::function<void(eval::RunRecord&&)>& deliver) {
  const long total = first + count;
  std::mutex mu;
  long next_run = first;  // the first run not yet handed out
  long delivered = 0;     // under mu
  std::string failure;
  // rank 0's own threads take one run at a time
  std::vector<std::thread> local;
  for (int t = 0; t < threads; ++t) {
    local.emplace_back([&] {
      while (true) {
        long i;
        {
          std::lock_guard<std::mutex> lock(mu);
          if (next_run >= total || !failure.empty()) return;
          i = next_run++;
        }
        try {
          eval::RunRecord r = run(i);
          std::lock_guard<std::mutex> lock(mu);
          deliver(std::move(r));
          ++delivered;
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(mu);
          if (failure.empty()) failure = std::string("rank 0: ") + e.what();
          return;
        }
      }
    });
  }
  int active = g_cluster.size - 1;  // workers not yet told to stop
  const long chunk = std::max(1, threads);
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (!failure.empty() || (active == 0 && delivered >= count)) break;
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      // an idle wait: answering a request up to 0.5 ms late costs far less than a spinning core
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    if (st.MPI_TAG == kTagRequest) {
      long request;
      MPI_Recv(&request, 1, MPI_LONG, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      long range[2];
      {
        std::lock_guard<std::mutex> lock(mu);
        range[0] = next_run;
        range[1] = std::min(total, next_run + chunk);
        next_run = range[1];
      }
      if (range[0] >= range[1]) --active;
      MPI_Send(range, 2, MPI_LONG, st.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
    } else if (st.MPI_TAG == kTagRows) {
      int n = 0;
      MPI_Get_count(&st, MPI_CHAR, &n);
      std::string bytes(static_cast<std::size_t>(n), '\0');
      MPI_Recv(bytes.data(), n, MPI_CHAR, st.MPI_SOURCE, kTagRows, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::vector<eval::RunRecord> records = Records(bytes);
      std::lock_guard<std::mutex> lock(mu);
      for (eval::RunRecord& r : records) {
        deliver(std::move(r));
        ++delivered;
      }
    } else if (st.MPI_TAG == kTagError) {
      int n = 0;
      MPI_Get_count(&st, MPI_CHAR, &n);
      std::string text(static_cast<std::size_t>(n), '\0');
      MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, kTagError, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::lock_guard<std::mutex> lock(mu);
      failure = text;
      break;
    }
  }
  std::string why;
  {
    std::lock_guard<std::mutex> lock(mu);
    why = failure;
  }
  if (!why.empty()) Abort(why + " (the campaign stops; its rows so far resume with --resume)");
  for (std::thread& t : local) t.join();
}

// every rank's bytes, concatenated in rank order, on every rank of `comm`
std::string AllGather(const std::string& bytes, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  const int n = static_cast<int>(bytes.size());
  std::vector<int> sizes(static_cast<std::size_t>(size)), offsets(sizes.size());
  MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, comm);
  int total = 0;
  for (std::size_t r = 0; r < sizes.size(); ++r) {
    offsets[r] = total;
    total += sizes[r];
  }
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Allgatherv(bytes.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, comm);
  return all;
}

}  // namespace

namespace {

class CampaignBackend final : public eval::Backend {
 public:
  bool Run(long first,
           long count,
           int threads,
           const std::function<eval::RunRecord(long)>& run,
           const std::function<void(eval::RunRecord&&)>& deliver) override {
    if (g_cluster.root()) {
      if (count < g_cluster.size) {
        std::cerr << "auvtune: warning: " << g_cluster.size << " ranks for " << count
                  << " runs: some ranks stay idle\n";
      }
      Root(first, count, threads, run, deliver);
      return true;
    }
    Worker(threads, run);
    return false;
  }
};

class SharedBackend final : public eval::Backend {
 public:
  bool Run(long first,
           long count,
           int threads,
           const std::function<eval::RunRecord(long)>& run,
           const std::function<void(eval::RunRecord&&)>& deliver) override {
    int rank = 0, size = 1;
    MPI_Comm_rank(g_eval, &rank);
    MPI_Comm_size(g_eval, &size);
    // this rank's share: i = rank, rank + size, ...
    std::vector<long> mine;
    for (long i = rank; i < count; i += size) mine.push_back(first + i);
    std::vector<eval::RunRecord> records(mine.size());
    ParallelFor(static_cast<int>(mine.size()), threads, [&](int k) {
      records[static_cast<std::size_t>(k)] = run(mine[static_cast<std::size_t>(k)]);
    });
    for (eval::RunRecord& r : Records(AllGather(Bytes(&records), g_eval))) deliver(std::move(r));
    return true;
  }
};

}  // namespace

eval::Backend* ClusterCampaignBackend() {
  static CampaignBackend backend;
  return g_cluster.size == 1 ? nullptr : &backend;
}

eval::Backend* ClusterSharedBackend() {
  static SharedBackend backend;
  return g_cluster.size == 1 ? nullptr : &backend;
}

tuner::StartRunner ClusterStartRunner() {
  if (g_cluster.size == 1) return {};
  return [](int count, const std::function<tuner::StartResult(int)>& run) {
    std::vector<tuner::StartResult> out(static_cast<std::size_t>(count));
    const int groups = std::min(count, g_cluster.size);
    if (groups <= 1) {
      for (int s = 0; s < count; ++s) out[static_cast<std::size_t>(s)] = run(s);
      return out;
    }
    // group g (the ranks r with r mod groups = g) runs starts g, g + groups, ..., sharing the
    // scenarios of each evaluation; its first rank sends the results to every rank
    const int color = g_cluster.rank % groups;
    MPI_Comm group;
    MPI_Comm_split(MPI_COMM_WORLD, color, g_cluster.rank, &group);
    int group_rank = 0;
    MPI_Comm_rank(group, &group_rank);
    g_eval = group;
    std::string bytes;
    try {
      for (int s = color; s < count; s += groups) {
        tuner::StartResult r = run(s);
        r.group = color;
        if (group_rank == 0) {
          std::int32_t index = s;
          bytes.append(reinterpret_cast<const char*>(&index), sizeof index);
          io::AppendBytes(r, &bytes);
        }
      }
    } catch (const std::exception& e) {
      Abort("rank " + std::to_string(g_cluster.rank) + ": " + e.what());
    }
    g_eval = MPI_COMM_WORLD;
    MPI_Comm_free(&group);
    const std::string all = AllGather(bytes, MPI_COMM_WORLD);
    const char* p = all.data();
    const char* end = p + all.size();
    while (p < end) {
      std::int32_t s = 0;
      if (end - p < static_cast<std::ptrdiff_t>(sizeof s)) Abort("the starts' results end early");
      std::memcpy(&s, p, sizeof s);
      p += sizeof s;
      if (s < 0 || s >= count) Abort("a start's result names no start");
      io::ReadBytes(&p, end, &out[static_cast<std::size_t>(s)]);
    }
    return out;
  };
}

std::function<bool(bool)> ClusterAgreement() {
  if (g_cluster.size == 1) return {};
  return [](bool stop) {  // among the ranks that share the evaluations
    int local = stop ? 1 : 0, any = 0;
    MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_LOR, g_eval);
    return any != 0;
  };
}

const Cluster& ThisCluster() { return g_cluster; }

ClusterSession::ClusterSession(int* argc, char*** argv) {
  if (!LaunchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_cluster.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_cluster.size);
}

ClusterSession::~ClusterSession() {
  if (g_started) MPI_Finalize();
}

bool BuiltWithMpi() { return true; }

long ShareFromRoot(long value) {
  if (g_cluster.size > 1) MPI_Bcast(&value, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  return value;
}

}  // namespace auv::app
