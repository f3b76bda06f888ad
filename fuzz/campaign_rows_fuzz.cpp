// A campaign's rows file, as --resume reads it (the rows of tests/data/campaign/small.json).
#include "auv/campaign/campaign_run.hpp"
#include "fuzz_target.hpp"

namespace {
const auv::campaign::Campaign& Small() {
  static const auv::campaign::Campaign c =
      auv::campaign::LoadCampaign(AUV_SOURCE_DIR "/tests/data/campaign/small.json");
  return c;
}
}  // namespace

AUV_FUZZ_TARGET({
  std::size_t valid = 0;
  auv::campaign::ParseRows(Small(), text, "fuzz.rows.csv", &valid);
})
