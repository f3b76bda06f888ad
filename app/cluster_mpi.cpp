// auvtune built with MPI: the ranks of an mpirun job, the campaign's runs handed out by rank 0, and
// the tune search's starts and scenarios shared out over groups of ranks.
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

std::size_t RowSize() { return 3 + MetricTable().size(); }

void Pack(const campaign::Row& r, double* out) {
  out[0] = static_cast<double>(r.run);
  out[1] = static_cast<double>(static_cast<int>(r.outcome));
  out[2] = r.t_end;
  std::size_t k = 3;
  for (const MetricInfo& m : MetricTable()) out[k++] = m.Of(r.metrics);
}

campaign::Row Unpack(const campaign::Campaign& c, const double* in) {
  const long run = static_cast<long>(in[0]);
  campaign::Row r;
  r.run = run;
  r.scenario = static_cast<int>(run / static_cast<long>(c.entries.size()));
  r.entry = static_cast<int>(run % static_cast<long>(c.entries.size()));
  r.outcome = static_cast<Outcome>(static_cast<int>(in[1]));
  r.t_end = in[2];
  std::size_t k = 3;
  for (const MetricInfo& m : MetricTable()) r.metrics.*m.member = in[k++];
  return r;
}

[[noreturn]] void Abort(const std::string& message) {
  std::cerr << "auvtune: error: " << message << "\n" << std::flush;
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::exit(1);
}

void Worker(const campaign::Campaign& c, int threads) {
  const std::size_t rs = RowSize();
  while (true) {
    long request = 0;
    MPI_Send(&request, 1, MPI_LONG, 0, kTagRequest, MPI_COMM_WORLD);
    long range[2];
    MPI_Recv(range, 2, MPI_LONG, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (range[0] >= range[1]) return;
    const int n = static_cast<int>(range[1] - range[0]);
    std::vector<double> buf(static_cast<std::size_t>(n) * rs);
    try {
      ParallelFor(
          n, threads, [&](int i) { Pack(campaign::RunOne(c, range[0] + i), &buf[static_cast<std::size_t>(i) * rs]); });
    } catch (const std::exception& e) {
      const std::string text = "rank " + std::to_string(g_cluster.rank) + ": " + e.what();
      MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kTagError, MPI_COMM_WORLD);
      // rank 0 ends the job
      MPI_Recv(range, 2, MPI_LONG, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::exit(1);
    }
    MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, 0, kTagRows, MPI_COMM_WORLD);
  }
}

void Root(const campaign::Campaign& c,
          long first,
          int threads,
          const campaign::RunOptions& o,
          const std::function<void(const campaign::Row&)>& sink) {
  const long total = c.runs();
  const std::size_t rs = RowSize();
  std::mutex mu;
  long next_run = first;                                            // the first run not yet handed out
  campaign::RowsInOrder delivered(first, total, sink, o.progress);  // under mu
  std::string failure;
  auto deliver = [&delivered](campaign::Row row) { delivered.Add(std::move(row)); };
  // rank 0's own threads take one run at a time
  std::vector<std::thread> local;
  for (int t = 0; t < threads; ++t) {
    local.emplace_back([&] {
      while (true) {
        long run;
        {
          std::lock_guard<std::mutex> lock(mu);
          if (next_run >= total || !failure.empty()) return;
          run = next_run++;
        }
        try {
          campaign::Row row = campaign::RunOne(c, run);
          std::lock_guard<std::mutex> lock(mu);
          deliver(std::move(row));
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(mu);
          if (failure.empty()) failure = std::string("rank 0: ") + e.what();
          return;
        }
      }
    });
  }
  int active = g_cluster.size - 1;  // workers not yet told to stop
  const long chunk = std::max(1, ResolveThreads(o.jobs));
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (!failure.empty() || (active == 0 && delivered.next() >= total)) break;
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
      int count = 0;
      MPI_Get_count(&st, MPI_DOUBLE, &count);
      std::vector<double> buf(static_cast<std::size_t>(count));
      MPI_Recv(buf.data(), count, MPI_DOUBLE, st.MPI_SOURCE, kTagRows, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::lock_guard<std::mutex> lock(mu);
      for (std::size_t k = 0; k + rs <= buf.size(); k += rs) deliver(Unpack(c, &buf[k]));
    } else if (st.MPI_TAG == kTagError) {
      int count = 0;
      MPI_Get_count(&st, MPI_CHAR, &count);
      std::string text(static_cast<std::size_t>(count), '\0');
      MPI_Recv(text.data(), count, MPI_CHAR, st.MPI_SOURCE, kTagError, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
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

// a ScenarioRun as bytes: its numbers, then its two strings (length-prefixed)
void Append(std::string* out, const void* p, std::size_t n) { out->append(static_cast<const char*>(p), n); }
void AppendText(std::string* out, const std::string& s) {
  const std::uint64_t n = s.size();
  Append(out, &n, sizeof n);
  out->append(s);
}
void PackRun(int index, const tuner::ScenarioRun& r, std::string* out) {
  const std::int32_t i = index, outcome = static_cast<std::int32_t>(r.outcome), invalid = r.invalid_gains;
  Append(out, &i, sizeof i);
  Append(out, &outcome, sizeof outcome);
  Append(out, &invalid, sizeof invalid);
  Append(out, &r.t_end, sizeof r.t_end);
  Append(out, &r.duration, sizeof r.duration);
  for (const MetricInfo& m : MetricTable()) {
    const double v = m.Of(r.metrics);
    Append(out, &v, sizeof v);
  }
  Append(out, &r.metrics.samples, sizeof r.metrics.samples);
  AppendText(out, r.scenario);
  AppendText(out, r.message);
}
template <class T>
T Take(const char** p) {
  T v;
  std::memcpy(&v, *p, sizeof v);
  *p += sizeof v;
  return v;
}
std::string TakeText(const char** p) {
  const auto n = Take<std::uint64_t>(p);
  std::string s(*p, n);
  *p += n;
  return s;
}

template <class T>
void AppendValue(std::string* out, T v) {
  Append(out, &v, sizeof v);
}
void AppendDoubles(std::string* out, const std::vector<double>& v) {
  AppendValue<std::uint64_t>(out, v.size());
  if (!v.empty()) Append(out, v.data(), v.size() * sizeof(double));
}
std::vector<double> TakeDoubles(const char** p) {
  std::vector<double> v(Take<std::uint64_t>(p));
  if (v.empty()) return v;  // no copy from or to an empty vector's (null) data
  std::memcpy(v.data(), *p, v.size() * sizeof(double));
  *p += v.size() * sizeof(double);
  return v;
}

// a start's result as bytes, after its index
void PackStart(int s, const tuner::StartResult& r, std::string* out) {
  AppendValue<std::int32_t>(out, s);
  AppendText(out, r.phase);
  AppendValue<std::int32_t>(out, r.cache_hits);
  AppendValue<std::int32_t>(out, r.stopped);
  AppendValue<std::int32_t>(out, r.spent);
  AppendText(out, r.stop_reason);
  AppendValue<std::int32_t>(out, r.code);
  AppendValue<std::int32_t>(out, r.group);
  AppendValue<std::uint64_t>(out, r.records.size());
  for (const tuner::EvaluationRecord& e : r.records) {
    AppendValue<std::int32_t>(out, e.replayed);
    AppendDoubles(out, e.x);
    AppendValue<double>(out, e.value.objective);
    AppendDoubles(out, e.value.constraints);
    AppendValue<std::int32_t>(out, e.value.failed);
  }
}
tuner::StartResult TakeStart(const char** p) {
  tuner::StartResult r;
  r.phase = TakeText(p);
  r.cache_hits = Take<std::int32_t>(p);
  r.stopped = Take<std::int32_t>(p) != 0;
  r.spent = Take<std::int32_t>(p) != 0;
  r.stop_reason = TakeText(p);
  r.code = Take<std::int32_t>(p);
  r.group = Take<std::int32_t>(p);
  r.records.resize(Take<std::uint64_t>(p));
  for (tuner::EvaluationRecord& e : r.records) {
    e.replayed = Take<std::int32_t>(p) != 0;
    e.x = TakeDoubles(p);
    e.value.objective = Take<double>(p);
    e.value.constraints = TakeDoubles(p);
    e.value.failed = Take<std::int32_t>(p);
  }
  return r;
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

tuner::ScenarioRunner ClusterScenarioRunner() {
  if (g_cluster.size == 1) return {};
  return [](int count,
            int threads,
            const std::function<void(int, tuner::ScenarioRun*)>& run,
            std::vector<tuner::ScenarioRun>* runs) {
    int rank = 0, size = 1;
    MPI_Comm_rank(g_eval, &rank);
    MPI_Comm_size(g_eval, &size);
    // this rank's share: i = rank, rank + size, ...
    std::vector<int> mine;
    for (int i = rank; i < count; i += size) mine.push_back(i);
    ParallelFor(static_cast<int>(mine.size()), threads, [&](int k) { run(mine[k], &(*runs)[mine[k]]); });
    std::string bytes;
    for (int i : mine) PackRun(i, (*runs)[i], &bytes);
    const std::string all = AllGather(bytes, g_eval);
    const char* p = all.data();
    const char* end = p + all.size();
    while (p < end) {
      const int i = Take<std::int32_t>(&p);
      tuner::ScenarioRun& r = (*runs)[static_cast<std::size_t>(i)];
      r.outcome = static_cast<Outcome>(Take<std::int32_t>(&p));
      r.invalid_gains = Take<std::int32_t>(&p) != 0;
      r.t_end = Take<double>(&p);
      r.duration = Take<double>(&p);
      for (const MetricInfo& m : MetricTable()) r.metrics.*m.member = Take<double>(&p);
      r.metrics.samples = Take<long>(&p);
      r.scenario = TakeText(&p);
      r.message = TakeText(&p);
    }
  };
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
        if (group_rank == 0) PackStart(s, r, &bytes);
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
      const int s = Take<std::int32_t>(&p);
      out[static_cast<std::size_t>(s)] = TakeStart(&p);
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

void RunCampaignOnCluster(const campaign::Campaign& c,
                          long first,
                          const campaign::RunOptions& o,
                          const std::function<void(const campaign::Row&)>& sink) {
  if (g_cluster.size == 1) {
    campaign::RunCampaign(c, first, o, sink);
    return;
  }
  const int threads = ResolveThreads(o.jobs);
  if (g_cluster.root()) {
    const long work = c.runs() - first;
    if (work < g_cluster.size) {
      std::cerr << "auvtune: warning: " << g_cluster.size << " ranks for " << work << " runs: some ranks stay idle\n";
    }
    Root(c, first, threads, o, sink);
  } else {
    Worker(c, threads);
  }
}

}  // namespace auv::app
