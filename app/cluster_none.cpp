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

tuner::ScenarioRunner ClusterScenarioRunner() { return {}; }
std::function<bool(bool)> ClusterAgreement() { return {}; }
tuner::StartRunner ClusterStartRunner() { return {}; }

void RunCampaignOnCluster(const campaign::Campaign& c,
                          long first,
                          const campaign::RunOptions& o,
                          const std::function<void(const campaign::Row&)>& sink) {
  campaign::RunCampaign(c, first, o, sink);
}

}  // namespace auv::app
