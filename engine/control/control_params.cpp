#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dualeye/control.hpp"

namespace dualeye {
namespace {

[[noreturn]] void reject(const std::string& key, const std::string& why) {
  throw std::invalid_argument("control." + key + ": " + why);
}

void check_gains(const char* key, const AxisValues& gains) {
  for (int axis = 0; axis < kAxes; ++axis) {
    const double g = gains[axis];
    // A negative gain turns the feedback into positive feedback; none of the laws means that.
    if (!std::isfinite(g) || g < 0) {
      std::ostringstream why;
      why << "must be finite and >= 0 (got " << g << ")";
      reject(std::string(key) + "[" + std::to_string(axis) + "]", why.str());
    }
  }
}

std::string known_laws() {
  std::string out;
  for (const std::string& name : controller_names()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

std::vector<std::string> controller_names() { return {"p", "p-onoff", "pid", "sta", "plugin"}; }

void validate(const ControlParams& params) {
  bool known = false;
  for (const std::string& name : controller_names()) known = known || name == params.law;
  if (!known) reject("law", "unknown '" + params.law + "' (known: " + known_laws() + ")");
  if (params.law == "plugin" && params.plugin_path.empty())
    reject("plugin.path", "required when control.law is 'plugin'");
  check_gains("kp", params.kp);
  check_gains("ki", params.ki);
  check_gains("kd", params.kd);
  check_gains("sta_beta", params.sta_beta);
  check_gains("sta_k1", params.sta_k1);
  check_gains("sta_k2", params.sta_k2);
  if (!std::isfinite(params.onoff_threshold_mm) || params.onoff_threshold_mm <= 0) {
    std::ostringstream why;
    why << "must be finite and > 0 (got " << params.onoff_threshold_mm << ")";
    reject("onoff_threshold_mm", why.str());
  }
}

}  // namespace dualeye
