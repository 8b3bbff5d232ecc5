// Random plausible MakeHuman bodies: the truth of virtual scans and the samples of the shape
// space prior. Adults 18 to 70 years, either gender, every macro slider and local slider of
// the model drawn independently (macro sliders uniform over the central 80% of their range,
// local sliders uniform in [-0.5, 0.5]), ethnic mix uniform on the simplex. Two seeds give
// independent draws; the prior and the virtual scans use different seeds.
#pragma once

#include <cstdint>

#include "core/splitmix64.h"
#include "makehuman/body_model.h"

namespace mnk::scan {

makehuman::BodyParams random_body_params(const makehuman::BodyModel& model, SplitMix64& rng);

}  // namespace mnk::scan
