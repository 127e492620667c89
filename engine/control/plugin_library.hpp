// A shared library loaded with dlopen and closed when the last owner goes (RAII), plus the plumbing every
// plug-in kind shares (dualeye/controller_plugin.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dualeye/control.hpp"
#include "dualeye/controller_plugin.h"

namespace dualeye {

class PluginLibrary {
 public:
  // Loads the file and checks dualeye_plugin_abi_version(). Throws std::runtime_error:
  // "<path>: cannot load: <dlerror>", "<path>: missing symbol dualeye_plugin_abi_version",
  // "<path>: ABI version 7, expected 1 to 2".
  explicit PluginLibrary(std::string path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;
  PluginLibrary(PluginLibrary&& other) noexcept;
  PluginLibrary& operator=(PluginLibrary&& other) noexcept;

  const std::string& path() const { return path_; }
  std::uint32_t abi_version() const { return abi_version_; }  // what the library reported, 1 or 2

  // Throws std::runtime_error "<path>: missing symbol <name>".
  void* symbol(const char* name) const;

  // A function the library exports. POSIX guarantees a dlsym'd object pointer converts to a function pointer.
  template <class Fn>
  Fn function(const char* name) const {
    return reinterpret_cast<Fn>(symbol(name));
  }

 private:
  std::string path_;
  void* handle_ = nullptr;
  std::uint32_t abi_version_ = 0;
};

// dualeye_controller_create and dualeye_driver_create.
using PluginCreateFn = void* (*)(const dualeye_thruster*, std::uint32_t, const char*);
using PluginDestroyFn = void (*)(void*);

// A new plug-in instance: calls `create` (the library's function `name`) with the thrusters and the params text.
// Throws std::runtime_error "<path>: <name> returned NULL".
void* create_instance(const PluginLibrary& library, PluginCreateFn create, const char* name,
                      const std::vector<ThrusterSpec>& thrusters, const std::string& params);

}  // namespace dualeye
