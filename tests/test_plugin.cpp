// Controller and driver plug-ins: the C plug-ins in tests/plugins loaded through the public factory functions,
// and each way a plug-in can be unusable giving its named error.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualeye/control.hpp"
#include "dualeye/controller_plugin.h"
#include "support/plugin_probe.hpp"
#include "support/thruster_layouts.hpp"

namespace dualeye {
namespace {

using test::Probe;


ControlParams plugin_params(const std::string& path, const std::string& text) {
  ControlParams p;
  p.law = "plugin";
  p.plugin_path = path;
  p.plugin_params = text;
  return p;  // linearise_dead_band stays true: no curves are needed for a plug-in
}

ControlInput at_x(double x_mm) {
  ControlInput in;
  in.time_s = 12.5;
  in.dt_s = 0.04;
  in.pose_valid = true;
  in.pose = {x_mm, 3, -60, -2};
  in.fitness = 0.9;
  in.setpoint = {600, 0, -67, 0};
  in.feedforward = {0, 0, 0, 0.25};
  return in;
}

std::string runtime_message(const ControlParams& params) {
  try {
    make_controller(params, test::papers_rov_thrusters(), {});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerPlugin, LoadsIsCalledAndItsVoltsComeOut) {
  Probe probe(DUALEYE_EXAMPLE_CONTROLLER);
  ASSERT_TRUE(probe.ok());
  const auto calls = probe.fn<std::uint32_t (*)()>("example_controller_calls");
  const auto live = probe.fn<std::uint32_t (*)()>("example_controller_live");
  const auto last = probe.fn<const dualeye_control_input* (*)()>("example_controller_last_input");
  ASSERT_TRUE(calls && live && last);
  const std::uint32_t calls_before = calls();
  {
    const auto controller = make_controller(plugin_params(DUALEYE_EXAMPLE_CONTROLLER, "kp=0.02"), test::papers_rov_thrusters(), {});
    EXPECT_EQ(live(), 1u);
    // What create saw: four thrusters, the first named, the params text.
    EXPECT_EQ(probe.fn<std::uint32_t (*)()>("example_controller_thruster_count")(), 4u);
    EXPECT_STREQ(probe.fn<const char* (*)()>("example_controller_first_name")(), "h_left");
    EXPECT_STREQ(probe.fn<const char* (*)()>("example_controller_params")(), "kp=0.02");

    // The plug-in's eq. 1: 0.02 * (600 - 700) + 2.5 = 0.5 V on every thruster.
    std::vector<double> volts(4, -1);
    controller->command(at_x(700), volts);
    EXPECT_EQ(calls(), calls_before + 1);
    for (double v : volts) EXPECT_NEAR(v, 0.5, 1e-12);
    // Its effort, read back through the linear map: 0.5 V is 80 % of each thruster's forward thrust, so 80 % of
    // every axis's capacity, and the two horizontal thrusters' equal moments cancel in yaw.
    const AxisValues effort = controller->last_effort();
    EXPECT_NEAR(effort[kAxisX], 0.8, 1e-12);
    EXPECT_NEAR(effort[kAxisY], 0.8, 1e-12);
    EXPECT_NEAR(effort[kAxisZ], 0.8, 1e-12);
    EXPECT_NEAR(effort[kAxisYaw], 0.0, 1e-12);

    // The input arrived field by field.
    const dualeye_control_input& in = *last();
    EXPECT_EQ(in.abi_version, DUALEYE_PLUGIN_ABI_VERSION);
    EXPECT_EQ(in.thruster_count, 4u);
    EXPECT_EQ(in.time_s, 12.5);
    EXPECT_EQ(in.dt_s, 0.04);
    EXPECT_EQ(in.pose_valid, 1);
    EXPECT_EQ(in.open_loop, 0);
    EXPECT_EQ(in.fitness, 0.9);
    EXPECT_EQ(in.pose[0], 700);
    EXPECT_EQ(in.pose[1], 3);
    EXPECT_EQ(in.pose[2], -60);
    EXPECT_EQ(in.pose[3], -2);
    EXPECT_EQ(in.setpoint[0], 600);
    EXPECT_EQ(in.setpoint[2], -67);
    EXPECT_EQ(in.feedforward[3], 0.25);

    // 0.02 * (600 - 900) + 2.5 = -3.5 V: the host clamps to 0 V.
    controller->command(at_x(900), volts);
    for (double v : volts) EXPECT_EQ(v, 0.0);
    ControlInput open = at_x(900);
    open.mode = ControlMode::open_loop;
    controller->command(open, volts);
    EXPECT_EQ(last()->open_loop, 1);
    for (double v : volts) EXPECT_EQ(v, 2.5);
    EXPECT_EQ(calls(), calls_before + 3);

    // reset() replaces the instance (the ABI has no reset of its own).
    controller->reset();
    EXPECT_EQ(live(), 1u);
    EXPECT_EQ(controller->name(), std::string("plugin:") + DUALEYE_EXAMPLE_CONTROLLER);
  }
  EXPECT_EQ(live(), 0u);  // destroy was called
}

TEST(ControllerPlugin, NonZeroReturnThrowsAndLeavesNeutral) {
  const auto controller = make_controller(plugin_params(DUALEYE_EXAMPLE_CONTROLLER, "fail=3"), test::papers_rov_thrusters(), {});
  std::vector<double> volts(4, 0.0);
  try {
    controller->command(at_x(700), volts);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), std::string(DUALEYE_EXAMPLE_CONTROLLER) +
                                         ": dualeye_controller_command returned 3");
  }
  for (double v : volts) EXPECT_EQ(v, 2.5);
}

TEST(ControllerPlugin, NonFiniteVoltThrowsNamingTheThruster) {
  const auto controller = make_controller(plugin_params(DUALEYE_EXAMPLE_CONTROLLER, "nan"), test::papers_rov_thrusters(), {});
  std::vector<double> volts(4);
  try {
    controller->command(at_x(700), volts);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("lateral"), std::string::npos) << e.what();
  }
}

TEST(ControllerPlugin, MissingFile) {
  const std::string path = "/nonexistent/dualeye_no_such_plugin.so";
  const std::string message = runtime_message(plugin_params(path, ""));
  EXPECT_EQ(message.rfind(path + ": cannot load: ", 0), 0u) << message;
}

TEST(ControllerPlugin, MissingSymbol) {
  // The driver plug-in has no controller functions.
  EXPECT_EQ(runtime_message(plugin_params(DUALEYE_EXAMPLE_DRIVER, "")),
            std::string(DUALEYE_EXAMPLE_DRIVER) + ": missing symbol dualeye_controller_create");
}

TEST(ControllerPlugin, BadAbiVersion) {
  EXPECT_EQ(runtime_message(plugin_params(DUALEYE_BAD_ABI_CONTROLLER, "")),
            std::string(DUALEYE_BAD_ABI_CONTROLLER) + ": ABI version 7, expected 1 to 2");
}

TEST(ControllerPlugin, CreateReturningNull) {
  EXPECT_EQ(runtime_message(plugin_params(DUALEYE_EXAMPLE_CONTROLLER, "null")),
            std::string(DUALEYE_EXAMPLE_CONTROLLER) + ": dualeye_controller_create returned NULL");
}

TEST(DriverPlugin, ReceivesEveryCommand) {
  Probe probe(DUALEYE_EXAMPLE_DRIVER);
  ASSERT_TRUE(probe.ok());
  const auto sends = probe.fn<std::uint32_t (*)()>("example_driver_sends");
  const auto live = probe.fn<std::uint32_t (*)()>("example_driver_live");
  const auto volt = probe.fn<double (*)(std::uint32_t)>("example_driver_last_volt");
  ASSERT_TRUE(sends && live && volt);
  const std::uint32_t before = sends();
  {
    const auto driver = load_driver(DUALEYE_EXAMPLE_DRIVER, "", test::papers_rov_thrusters());
    EXPECT_EQ(live(), 1u);
    const std::vector<double> volts{0.5, 1.0, 2.5, 4.75};
    driver->send({3.25, volts, {0.5, -0.25, 1.0, -1.0}, false});
    EXPECT_EQ(sends(), before + 1);
    EXPECT_EQ(probe.fn<double (*)()>("example_driver_last_time")(), 3.25);
    EXPECT_EQ(probe.fn<std::uint32_t (*)()>("example_driver_last_count")(), 4u);
    for (std::uint32_t i = 0; i < 4; ++i) EXPECT_EQ(volt(i), volts[i]);
    // Version 2: the axis efforts and the neutral flag arrive as sent.
    const auto effort = probe.fn<double (*)(std::uint32_t)>("example_driver_last_effort");
    ASSERT_TRUE(effort);
    EXPECT_EQ(effort(0), 0.5);
    EXPECT_EQ(effort(1), -0.25);
    EXPECT_EQ(effort(2), 1.0);
    EXPECT_EQ(effort(3), -1.0);
    EXPECT_EQ(probe.fn<std::int32_t (*)()>("example_driver_last_neutral")(), 0);
    std::vector<double> neutral(4, 0.0);
    driver->send(neutral_command(4.0, neutral));
    EXPECT_EQ(probe.fn<std::int32_t (*)()>("example_driver_last_neutral")(), 1);
    EXPECT_EQ(effort(0), 0.0);
    for (std::uint32_t i = 0; i < 4; ++i) EXPECT_EQ(volt(i), kNeutralVolts);
    EXPECT_THROW(driver->send({3.5, std::vector<double>(3, 2.5)}), std::invalid_argument);
  }
  EXPECT_EQ(live(), 0u);
}

// A driver built against ABI version 1 still loads and gets the volts; the efforts never reach it.
TEST(DriverPlugin, VersionOneStillLoads) {
  Probe probe(DUALEYE_EXAMPLE_DRIVER_V1);
  ASSERT_TRUE(probe.ok());
  const auto volt = probe.fn<double (*)(std::uint32_t)>("example_driver_last_volt");
  ASSERT_TRUE(volt);
  const auto driver = load_driver(DUALEYE_EXAMPLE_DRIVER_V1, "", test::papers_rov_thrusters());
  const std::vector<double> volts{1.5, 2.0, 3.0, 3.5};
  driver->send({7.0, volts, {1, 1, 1, 1}, false});
  EXPECT_EQ(probe.fn<double (*)()>("example_driver_last_time")(), 7.0);
  for (std::uint32_t i = 0; i < 4; ++i) EXPECT_EQ(volt(i), volts[i]);
  EXPECT_EQ(probe.fn<std::int32_t (*)()>("example_driver_last_neutral")(), -1);
  EXPECT_EQ(probe.fn<double (*)(std::uint32_t)>("example_driver_last_effort")(0), 0.0);
}

TEST(DriverPlugin, FailureAndLoadErrors) {
  const auto failing = load_driver(DUALEYE_EXAMPLE_DRIVER, "fail=2", test::papers_rov_thrusters());
  try {
    failing->send({0, std::vector<double>(4, 2.5)});
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), std::string(DUALEYE_EXAMPLE_DRIVER) + ": dualeye_driver_send_v2 returned 2");
  }
  const auto message = [](const std::string& path) {
    try {
      load_driver(path, "", test::papers_rov_thrusters());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(DUALEYE_EXAMPLE_CONTROLLER),
            std::string(DUALEYE_EXAMPLE_CONTROLLER) + ": missing symbol dualeye_driver_send_v2");
  EXPECT_EQ(message("/nonexistent/driver.so").rfind("/nonexistent/driver.so: cannot load: ", 0), 0u);
  EXPECT_EQ(message(DUALEYE_BAD_ABI_CONTROLLER),
            std::string(DUALEYE_BAD_ABI_CONTROLLER) + ": ABI version 7, expected 1 to 2");
}

}  // namespace
}  // namespace dualeye
