#include <algorithm>
#include <stdexcept>

#include "dualeye/control.hpp"
#include "engine/control/plugin_library.hpp"

namespace dualeye {
namespace {

constexpr const char* kCreate = "dualeye_driver_create";
using SendV1Fn = int (*)(void*, double, const double*, std::uint32_t);
using SendV2Fn = int (*)(void*, const dualeye_driver_command*);

// A version 1 driver gets the volts alone (dualeye_driver_send), a version 2 one the volts with the axis
// efforts (dualeye_driver_send_v2); each library needs only the send function of the version it reports.
class PluginDriver final : public ThrusterDriver {
 public:
  PluginDriver(const std::string& path, const std::string& params, const std::vector<ThrusterSpec>& thrusters)
      : library_(path),
        send_v1_(library_.abi_version() == 1 ? library_.function<SendV1Fn>("dualeye_driver_send") : nullptr),
        send_v2_(library_.abi_version() >= 2 ? library_.function<SendV2Fn>("dualeye_driver_send_v2") : nullptr),
        destroy_(library_.function<PluginDestroyFn>("dualeye_driver_destroy")),
        count_(thrusters.size()),
        self_(create_instance(library_, library_.function<PluginCreateFn>(kCreate), kCreate, thrusters, params)) {}
  ~PluginDriver() override { destroy_(self_); }
  PluginDriver(const PluginDriver&) = delete;
  PluginDriver& operator=(const PluginDriver&) = delete;

  void send(const DriverCommand& command) override {
    if (command.volts.size() != count_)
      throw std::invalid_argument(library_.path() + ": " + std::to_string(command.volts.size()) + " volts for " +
                                  std::to_string(count_) + " thrusters");
    const auto count = static_cast<std::uint32_t>(count_);
    int rc = 0;
    if (send_v2_) {
      dualeye_driver_command c{};
      c.abi_version = library_.abi_version();
      c.thruster_count = count;
      c.time_s = command.time_s;
      c.volts = command.volts.data();
      std::copy(command.effort.begin(), command.effort.end(), c.effort);
      c.neutral = command.neutral ? 1 : 0;
      rc = send_v2_(self_, &c);
    } else {
      rc = send_v1_(self_, command.time_s, command.volts.data(), count);
    }
    if (rc != 0)
      throw std::runtime_error(library_.path() + ": " + (send_v2_ ? "dualeye_driver_send_v2" : "dualeye_driver_send") +
                               " returned " + std::to_string(rc));
  }

 private:
  PluginLibrary library_;  // first member: closed only after the instance is destroyed
  SendV1Fn send_v1_;
  SendV2Fn send_v2_;
  PluginDestroyFn destroy_;
  std::size_t count_;
  void* self_;
};

}  // namespace

DriverCommand neutral_command(double time_s, std::span<double> volts) {
  std::fill(volts.begin(), volts.end(), kNeutralVolts);
  DriverCommand command;
  command.time_s = time_s;
  command.volts = volts;
  command.neutral = true;
  return command;
}

std::unique_ptr<ThrusterDriver> load_driver(const std::string& path, const std::string& params,
                                            const std::vector<ThrusterSpec>& thrusters) {
  if (thrusters.empty()) throw std::invalid_argument("thrusters: at least one is needed");
  return std::make_unique<PluginDriver>(path, params, thrusters);
}

}  // namespace dualeye
