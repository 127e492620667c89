#include <stdexcept>

#include "dualeye/control.hpp"
#include "engine/control/plugin_library.hpp"

namespace dualeye {
namespace {

constexpr const char* kCreate = "dualeye_driver_create";
using SendFn = int (*)(void*, double, const double*, std::uint32_t);

class PluginDriver final : public ThrusterDriver {
 public:
  PluginDriver(const std::string& path, const std::string& params, const std::vector<ThrusterSpec>& thrusters)
      : library_(path),
        send_(library_.function<SendFn>("dualeye_driver_send")),
        destroy_(library_.function<PluginDestroyFn>("dualeye_driver_destroy")),
        count_(thrusters.size()),
        self_(create_instance(library_, library_.function<PluginCreateFn>(kCreate), kCreate, thrusters, params)) {}
  ~PluginDriver() override { destroy_(self_); }
  PluginDriver(const PluginDriver&) = delete;
  PluginDriver& operator=(const PluginDriver&) = delete;

  void send(double time_s, std::span<const double> volts) override {
    if (volts.size() != count_)
      throw std::invalid_argument(library_.path() + ": " + std::to_string(volts.size()) + " volts for " +
                                  std::to_string(count_) + " thrusters");
    const int rc = send_(self_, time_s, volts.data(), static_cast<std::uint32_t>(volts.size()));
    if (rc != 0) throw std::runtime_error(library_.path() + ": dualeye_driver_send returned " + std::to_string(rc));
  }

 private:
  PluginLibrary library_;  // first member: closed only after the instance is destroyed
  SendFn send_;
  PluginDestroyFn destroy_;
  std::size_t count_;
  void* self_;
};

}  // namespace

std::unique_ptr<ThrusterDriver> load_driver(const std::string& path, const std::string& params,
                                            const std::vector<ThrusterSpec>& thrusters) {
  if (thrusters.empty()) throw std::invalid_argument("thrusters: at least one is needed");
  return std::make_unique<PluginDriver>(path, params, thrusters);
}

}  // namespace dualeye
