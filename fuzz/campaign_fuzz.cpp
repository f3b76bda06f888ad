// A campaign (references resolve inside configs/campaigns/).
#include "auv/campaign/campaign_job.hpp"
#include "fuzz_target.hpp"

AUV_FUZZ_TARGET(auv::campaign::ParseCampaign(text, "fuzz.json", AUV_SOURCE_DIR "/configs/campaigns"))
