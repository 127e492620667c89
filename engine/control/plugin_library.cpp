#include "engine/control/plugin_library.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <utility>

namespace dualeye {

PluginLibrary::PluginLibrary(std::string path) : path_(std::move(path)) {
  // RTLD_NOW: a plug-in with an unresolved symbol fails here, at start-up, not mid-docking.
  // RTLD_LOCAL: two plug-ins may export the same names without one shadowing the other.
  handle_ = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    throw std::runtime_error(path_ + ": cannot load: " + (why ? why : "unknown error"));
  }
  try {
    abi_version_ = function<std::uint32_t (*)()>("dualeye_plugin_abi_version")();
    if (abi_version_ < DUALEYE_PLUGIN_ABI_OLDEST || abi_version_ > DUALEYE_PLUGIN_ABI_VERSION)
      throw std::runtime_error(path_ + ": ABI version " + std::to_string(abi_version_) + ", expected " +
                               std::to_string(DUALEYE_PLUGIN_ABI_OLDEST) + " to " +
                               std::to_string(DUALEYE_PLUGIN_ABI_VERSION));
  } catch (...) {
    // No destructor runs for a throwing constructor.
    dlclose(handle_);
    throw;
  }
}

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

PluginLibrary::PluginLibrary(PluginLibrary&& other) noexcept
    : path_(std::move(other.path_)), handle_(std::exchange(other.handle_, nullptr)) {}

PluginLibrary& PluginLibrary::operator=(PluginLibrary&& other) noexcept {
  if (this != &other) {
    if (handle_) dlclose(handle_);
    path_ = std::move(other.path_);
    handle_ = std::exchange(other.handle_, nullptr);
  }
  return *this;
}

void* PluginLibrary::symbol(const char* name) const {
  dlerror();  // clear, so a stale message is not taken for this lookup's
  void* address = handle_ ? dlsym(handle_, name) : nullptr;
  if (!address) throw std::runtime_error(path_ + ": missing symbol " + name);
  return address;
}

namespace {

// The thrusters as the C ABI sees them. The names point into `thrusters`, so the result is only good while
// that vector lives unchanged; it is built right before each create call.
std::vector<dualeye_thruster> c_thrusters(const std::vector<ThrusterSpec>& thrusters) {
  std::vector<dualeye_thruster> out;
  out.reserve(thrusters.size());
  for (const ThrusterSpec& spec : thrusters) {
    dualeye_thruster t{};
    t.name = spec.name.c_str();
    for (int axis = 0; axis < kAxes; ++axis) t.effect[axis] = spec.effect[axis];
    t.max_thrust_n = spec.max_thrust_n;
    t.max_reverse_thrust_n = spec.max_reverse_thrust_n;
    t.dead_band_v = spec.dead_band_v;
    out.push_back(t);
  }
  return out;
}

}  // namespace

void* create_instance(const PluginLibrary& library, PluginCreateFn create, const char* name,
                      const std::vector<ThrusterSpec>& thrusters, const std::string& params) {
  const std::vector<dualeye_thruster> c = c_thrusters(thrusters);
  void* self = create(c.data(), static_cast<std::uint32_t>(c.size()), params.c_str());
  if (!self) throw std::runtime_error(library.path() + ": " + name + " returned NULL");
  return self;
}

}  // namespace dualeye
