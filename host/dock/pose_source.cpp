#include "host/dock/pose_source.hpp"

#include <stdexcept>

#include "dualeye/errors.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/dock/led_pose_source.hpp"
#include "host/dock/stereo_pose_source.hpp"

namespace dualeye::dock {

std::unique_ptr<PoseSource> make_pose_source(const DockScenario& scenario, const DockSettings& settings) {
  const std::string& name = settings.estimator.empty() ? scenario.estimator : settings.estimator;
  if (name == kStereoEstimator) return std::make_unique<StereoPoseSource>(dock_tracker(scenario, settings));
  const char* method = name == kLedPaperEstimator ? led::kPaperMethod
                       : name == kLedPnpEstimator ? led::kPnpMethod
                                                  : nullptr;
  if (!method)
    throw UsageError("unknown estimator '" + name + "' (known: " + kStereoEstimator + ", " + kLedPaperEstimator +
                     ", " + kLedPnpEstimator + ")");
  try {
    return std::make_unique<LedPoseSource>(scenario, settings.led, method, settings.seed);
  } catch (const std::invalid_argument& e) {  // an `led` key out of range, named by led::validate
    const std::string file = settings.config_file.empty() ? "" : settings.config_file + ": ";
    throw UsageError(file + e.what());
  }
}

}  // namespace dualeye::dock
