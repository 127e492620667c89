// bench_robustness's realism matrix (issue 15): the tracker and the baseline on imagery with the physics host/sim's
// defaults leave out, each knob alone and all combined (host/sim/realism), at 550 and 850 mm, and on the POV-Ray
// corpus (host/sim/povray), which host/sim did not render at all. Per cell the median depth bias (z, left camera
// frame, estimate - truth) beside the median position error, for both methods.
#pragma once

#include <string>

namespace dualeye::bench {

// Prints the Markdown table; povray_cache: the folder POV-Ray's frames are cached in.
void print_realism_matrix(int sim_frames, const std::string& povray_cache);

}  // namespace dualeye::bench
