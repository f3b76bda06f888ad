#pragma once
// The ranks of an MPI job. auvtune is one binary: built with MPI when CMake finds it (Debian's
// OpenMPI), it starts MPI only when mpirun (or srun) launched it; otherwise it is one rank, and
// every command works as without MPI. `campaign` spreads its runs, and `tune` its independent starts
// and the scenarios of each evaluation, over every rank and their threads; the other commands run
// on rank 0 alone.

#include <functional>

#include "auv/eval/evaluate.hpp"
#include "auv/tuner/tune.hpp"

namespace auv::app {

struct Cluster {
  int rank{0};
  int size{1};
  bool root() const { return rank == 0; }
};

/// This process's place in the job (rank 0 of 1 without mpirun).
const Cluster& ThisCluster();

/// Starts MPI when the process was launched as a rank of an MPI job (and auvtune was built with
/// MPI); ends it when destroyed. One per process, in main().
class ClusterSession {
 public:
  ClusterSession(int* argc, char*** argv);
  ~ClusterSession();
  ClusterSession(const ClusterSession&) = delete;
  ClusterSession& operator=(const ClusterSession&) = delete;
};

/// Whether auvtune was built with MPI.
bool BuiltWithMpi();

/// Rank 0's `value` on every rank (every rank must call it; the value itself without MPI).
long ShareFromRoot(long value);

/// The back end of campaigns on several ranks: every rank runs runs, each with its threads;
/// ranks ask rank 0 for chunks of runs (their thread count) as they finish them, so a long or
/// diverging run stalls no one, and send the records back; rank 0 alone receives them. Every rank
/// must evaluate the same runs. A run that fails on any rank ends the whole job: rank 0 prints the
/// message and every rank exits with status 1. nullptr (this process's threads) on one rank.
eval::Backend* ClusterCampaignBackend();

/// The back end of `tune` on several ranks: every rank runs the same (deterministic) search, and
/// the scenarios of each evaluation are shared out, run i to rank i mod size (of the ranks that
/// share the evaluations), then gathered on every rank, so that all ranks see the same runs and
/// take the same path. nullptr on one rank.
eval::Backend* ClusterSharedBackend();
/// The ranks' agreement to stop (any rank's signal or wall-time budget stops all); empty on one rank.
std::function<bool(bool)> ClusterAgreement();
/// For `tune` on several ranks: the search's K independent starts run on min(K, size) groups of
/// ranks at once (group g: the ranks r with r mod groups = g; it runs starts g, g + groups, ...),
/// each group sharing the scenarios of its evaluations (and its agreement to stop); the starts'
/// results then go to every rank, so that all take the same path after them. With S scenarios a
/// job uses up to S x K ranks. Empty (one after the other) on one rank.
tuner::StartRunner ClusterStartRunner();

}  // namespace auv::app
