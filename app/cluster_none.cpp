// auvtune built without MPI: one rank.

#include "cluster.hpp"

namespace auv::app {

const Cluster& ThisCluster() {
  static const Cluster one;
  return one;
}

ClusterSession::ClusterSession(int*, char***) {}
ClusterSession::~ClusterSession() = default;

bool BuiltWithMpi() { return false; }

long ShareFromRoot(long value) { return value; }

eval::Backend* ClusterCampaignBackend() { return nullptr; }
eval::Backend* ClusterSharedBackend() { return nullptr; }
std::function<bool(bool)> ClusterAgreement() { return {}; }
tuner::StartRunner ClusterStartRunner() { return {}; }

}  // namespace auv::app
