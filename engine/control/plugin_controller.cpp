#include "engine/control/plugin_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/control/allocation.hpp"
#include "engine/control/plugin_library.hpp"
#include "engine/control/thrust_linearisation.hpp"

namespace dualeye {
namespace {

constexpr const char* kCreate = "dualeye_controller_create";
using CommandFn = int (*)(void*, const dualeye_control_input*, double*);

class PluginController final : public ThrusterController {
 public:
  PluginController(const std::string& path, const std::string& params, const std::vector<ThrusterSpec>& thrusters)
      : library_(path),
        create_(library_.function<PluginCreateFn>(kCreate)),
        command_(library_.function<CommandFn>("dualeye_controller_command")),
        destroy_(library_.function<PluginDestroyFn>("dualeye_controller_destroy")),
        params_(params),
        thrusters_(thrusters),
        allocation_(thrusters),
        buffer_(thrusters.size()),
        thrusts_(thrusters.size()) {
    self_ = create();
  }
  ~PluginController() override { destroy_(self_); }
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  std::string name() const override { return "plugin:" + library_.path(); }

  // The ABI has no reset, so a fresh instance stands in for "forget the state". It is made before the old one
  // goes: a failing create leaves the controller as it was (and throws).
  void reset() override {
    void* fresh = create();
    destroy_(self_);
    self_ = fresh;
  }

  void command(const ControlInput& in, std::span<double> volts) override;
  // The plug-in gives volts only: its effort is read back through the thrusters' linear map and the
  // allocation's wrench, so a driver that wants efforts (MANUAL_CONTROL) can drive a plug-in's vehicle too.
  AxisValues last_effort() const override { return last_effort_; }

 private:
  void* create() const { return create_instance(library_, create_, kCreate, thrusters_, params_); }
  [[noreturn]] void fail(std::span<double> volts, const std::string& why) const {
    std::fill(volts.begin(), volts.end(), kNeutralVolts);
    throw std::runtime_error(library_.path() + ": " + why);
  }

  PluginLibrary library_;  // first member: closed only after the instance below is destroyed
  PluginCreateFn create_;
  CommandFn command_;
  PluginDestroyFn destroy_;
  std::string params_;
  std::vector<ThrusterSpec> thrusters_;
  Allocation allocation_;
  std::vector<double> buffer_, thrusts_;
  AxisValues last_effort_{};
  void* self_ = nullptr;
};

void PluginController::command(const ControlInput& in, std::span<double> volts) {
  if (volts.size() != thrusters_.size())
    throw std::invalid_argument(name() + ": " + std::to_string(volts.size()) + " volts for " +
                                std::to_string(thrusters_.size()) + " thrusters");
  dualeye_control_input c{};
  c.abi_version = library_.abi_version();
  c.thruster_count = static_cast<std::uint32_t>(thrusters_.size());
  c.time_s = in.time_s;
  c.dt_s = in.dt_s;
  c.pose_valid = in.pose_valid ? 1 : 0;
  c.fitness = in.fitness;
  c.open_loop = in.mode == ControlMode::open_loop ? 1 : 0;
  const AxisValues pose = in.pose.values(), setpoint = in.setpoint.values();
  for (int axis = 0; axis < kAxes; ++axis) {
    c.pose[axis] = pose[axis];
    c.setpoint[axis] = setpoint[axis];
    c.feedforward[axis] = in.feedforward[axis];
  }
  // NaN-filled, so an entry the plug-in forgot to write is caught below instead of sending stale volts.
  std::fill(buffer_.begin(), buffer_.end(), std::numeric_limits<double>::quiet_NaN());
  const int rc = command_(self_, &c, buffer_.data());
  if (rc != 0) fail(volts, "dualeye_controller_command returned " + std::to_string(rc));
  for (std::size_t i = 0; i < volts.size(); ++i) {
    // A non-finite voltage means the plug-in's arithmetic broke; guessing a value for it would hide that.
    if (!std::isfinite(buffer_[i]))
      fail(volts, "dualeye_controller_command gave a non-finite voltage for thruster '" + thrusters_[i].name + "'");
    volts[i] = std::clamp(buffer_[i], 0.0, kMaxVolts);
    thrusts_[i] = linear_thrust(volts[i], thrusters_[i]);
  }
  last_effort_ = allocation_.effort_of(thrusts_);
}

}  // namespace

std::unique_ptr<ThrusterController> make_plugin_controller(const std::string& path, const std::string& params,
                                                           const std::vector<ThrusterSpec>& thrusters) {
  if (thrusters.empty()) throw std::invalid_argument("thrusters: at least one is needed");
  return std::make_unique<PluginController>(path, params, thrusters);
}

}  // namespace dualeye
