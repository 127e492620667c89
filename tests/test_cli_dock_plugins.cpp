// `dualeye dock` with controller and driver plug-ins that cannot be used, through the binary and the real shared
// libraries of tests/plugins: each way a plug-in fails to load or start is a config error (exit 2) whose one
// stderr line names the config file, the key, the path and what is wrong with it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::expect_failure;
using test::run_dualeye;
using test::ScratchDir;
using test::write_text;

constexpr const char* kMissingFile = "/nonexistent/dualeye_no_such_plugin.so";

struct Case {
  std::string path, params;
  std::string expected;  // the engine's words after "<path>: "
};

class DockPluginCli : public ::testing::Test {
 protected:
  DockPluginCli() : dir_("dock-cli-plugin") { write_text(text_file(), "not a shared library\n"); }
  std::string text_file() const { return dir_ / "notes.so"; }
  std::string config() const { return dir_ / "cfg.yml"; }
  std::string out() const { return dir_ / "out"; }

  // `section` is the YAML under control:, e.g. "law: plugin, plugin: {path: ..., params: ...}".
  test::CommandResult dock(const std::string& section, const std::string& extra = "") const {
    write_text(config(), "control: {" + section + "}\n");
    return run_dualeye("dock --config '" + config() + "' --duration 0.2 --out '" + out() + "'" + extra);
  }
  static std::string entry(const Case& c) { return "{path: '" + c.path + "', params: '" + c.params + "'}"; }
  // The one line: "<config>: <key>: <path>: <what>".
  std::string named(const char* key, const Case& c) const {
    return config() + ": " + key + ": " + c.path + ": " + c.expected;
  }

  // The library does not load, or is no dualeye plug-in at all, or is one of `kind_cases`: each through the
  // binary with the plug-in given as `yaml` + its entry, an exit 2 naming `key`.
  void expect_config_errors(const char* key, const std::string& yaml, const std::vector<Case>& kind_cases) const {
    std::vector<Case> cases = {{kMissingFile, "", "cannot load: "},
                               {text_file(), "", "cannot load: "},
                               {DUALEYE_NOT_A_PLUGIN, "", "missing symbol dualeye_plugin_abi_version"},
                               {DUALEYE_BAD_ABI_CONTROLLER, "", "ABI version 7, expected 1 to 2"}};
    cases.insert(cases.end(), kind_cases.begin(), kind_cases.end());
    for (const Case& c : cases) {
      SCOPED_TRACE(c.path + " " + c.params);
      expect_failure(dock(yaml + entry(c)), 2, named(key, c));
    }
  }

 private:
  ScratchDir dir_;
};

// The driver plug-in has no controller functions; "null" makes the example controller's create fail.
TEST_F(DockPluginCli, AControllerThatCannotBeUsedIsAConfigError) {
  expect_config_errors("control.plugin.path", "law: plugin, plugin: ",
                       {{DUALEYE_EXAMPLE_DRIVER, "", "missing symbol dualeye_controller_create"},
                        {DUALEYE_EXAMPLE_CONTROLLER, "null", "dualeye_controller_create returned NULL"}});
}

TEST_F(DockPluginCli, ADriverThatCannotBeUsedIsAConfigError) {
  expect_config_errors("control.driver.path", "driver: ",
                       {{DUALEYE_EXAMPLE_CONTROLLER, "", "missing symbol dualeye_driver_send"},
                        {DUALEYE_EXAMPLE_DRIVER, "null", "dualeye_driver_create returned NULL"}});
}

// --runs loads the plug-in in every worker; the first failure is the one reported, on its own line.
TEST_F(DockPluginCli, ParallelRunsReportTheFailureOnce) {
  const Case c{kMissingFile, "", "cannot load: "};
  expect_failure(dock("law: plugin, plugin: " + entry(c), " --runs 3 --threads 2"), 2,
                 named("control.plugin.path", c));
}

// --law plugin names the config key that is missing, as the config file spells it.
TEST_F(DockPluginCli, PluginLawWithoutAPathNamesTheKey) {
  const auto r = run_dualeye("dock --law plugin --duration 0.2 --out '" + out() + "'");
  expect_failure(r, 2, "control.plugin.path: required when control.law is 'plugin'");
}

// A plug-in that loads but fails during the run is not a config error: the loop latches the fail-safe, the run
// ends normally and says why (docs/docking.md).
TEST_F(DockPluginCli, AFailingCallDuringTheRunLatchesTheFailSafe) {
  const auto r = dock(std::string("law: plugin, plugin: {path: '") + DUALEYE_EXAMPLE_CONTROLLER + "', params: 'fail=3'}");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(std::string("not docked (failsafe: ") + DUALEYE_EXAMPLE_CONTROLLER +
                       ": dualeye_controller_command returned 3)"),
            std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace dualeye
