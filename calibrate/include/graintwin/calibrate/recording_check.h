// Before any run: every recording opens as the twin would open it, its simulator rig is chosen,
// and the rig and material load with every free parameter at each end of its range (so an
// unknown key or a range outside a key's physical bounds is refused, naming the parameter, the
// recording and what the material reader expected).
#pragma once

#include "graintwin/calibrate/campaign_spec.h"

namespace graintwin::calibrate {

// Throws InputError naming the recording or the parameter.
void checkRecordings(const CampaignSpec& spec);

}  // namespace graintwin::calibrate
