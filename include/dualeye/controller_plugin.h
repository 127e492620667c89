/* The stable C ABI for a vehicle integrator's own thruster controller or thruster driver, loaded at run time
 * from a shared library named in the config (control.plugin.path, control.driver.path), so that dualeye is
 * never rebuilt for a vehicle. Plain C types only; every struct starts with its ABI version. A library that does
 * not load, lacks a symbol, reports another ABI version or returns NULL from create stops `dualeye dock` with
 * exit code 2 and one line naming the key; a failing call during the run latches the fail-safe instead.
 *
 * Units and frames: millimetres, degrees, seconds, volts. Poses are the marker in the vehicle frame H
 * (x forward, y starboard, z down). Axis order: x, y, z, yaw. Command voltages 0..5 V, 2.5 V neutral; below
 * 2.5 V a thruster pushes along its positive direction.
 *
 * A controller plug-in exports:
 *   uint32_t dualeye_plugin_abi_version(void);            must return DUALEYE_PLUGIN_ABI_VERSION
 *   void* dualeye_controller_create(const dualeye_thruster* thrusters, uint32_t thruster_count,
 *                                   const char* params);  NULL on failure; params from the config, "" if none
 *   int dualeye_controller_command(void* self, const dualeye_control_input* in, double* volts);
 *                                   writes in->thruster_count volts; returns 0, or non-zero on failure (the
 *                                   loop then puts every thruster at neutral and says why)
 *   void dualeye_controller_destroy(void* self);
 * A driver plug-in (what would send the commands to the hardware) exports the version function and:
 *   void* dualeye_driver_create(const dualeye_thruster* thrusters, uint32_t thruster_count, const char* params);
 *   version 1: int dualeye_driver_send(void* self, double time_s, const double* volts, uint32_t thruster_count);
 *   version 2: int dualeye_driver_send_v2(void* self, const dualeye_driver_command* command);
 *              (the volts and the four axis efforts they were allocated from, for a vehicle that does its own
 *              mixing, such as ArduSub's MANUAL_CONTROL)
 *   void dualeye_driver_destroy(void* self);
 *   Both return 0, or non-zero on failure (the loop then puts every thruster at neutral and says why).
 * The pointers passed in are valid only during the call; copy what you keep.
 *
 * Versions: dualeye loads plug-ins that report version 1 or 2. A controller's functions are the same in both;
 * dualeye_control_input.abi_version carries the version the plug-in reported. Only drivers differ.
 */
#ifndef DUALEYE_CONTROLLER_PLUGIN_H
#define DUALEYE_CONTROLLER_PLUGIN_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version this header describes; DUALEYE_PLUGIN_ABI_OLDEST is the oldest one dualeye still loads. */
#define DUALEYE_PLUGIN_ABI_VERSION 2u
#define DUALEYE_PLUGIN_ABI_OLDEST 1u

typedef struct dualeye_thruster {
  const char* name;
  double effect[4];            /* wrench of +1 N: force x, y, z (N/N), yaw moment (N m / N) */
  double max_thrust_n;         /* at 0 V */
  double max_reverse_thrust_n; /* magnitude at 5 V */
  double dead_band_v;
} dualeye_thruster;

typedef struct dualeye_control_input {
  uint32_t abi_version;    /* the version the plug-in reported (1 or 2) */
  uint32_t thruster_count; /* length of the volts array to fill */
  double time_s;
  double dt_s;             /* since the previous call; 0 on the first */
  int32_t pose_valid;      /* 0: no usable pose this frame */
  double pose[4];          /* marker in H: x_mm, y_mm, z_mm, yaw_deg */
  double fitness;          /* 1 = perfect match */
  int32_t open_loop;       /* 0: regulate to setpoint (+ feedforward); 1: feedforward only (search sweep) */
  double setpoint[4];      /* desired marker pose in H: x_mm, y_mm, z_mm, yaw_deg */
  double feedforward[4];   /* axis effort, -1..1 of each axis's capacity */
} dualeye_control_input;

/* Version 2: one command to a driver. */
typedef struct dualeye_driver_command {
  uint32_t abi_version;    /* 2 */
  uint32_t thruster_count; /* length of volts */
  double time_s;
  const double* volts;     /* per thruster, 0..5 V, 2.5 V neutral */
  double effort[4];        /* axis effort x, y, z, yaw, -1..1 of each axis's capacity, that volts came from;
                              all 0 when neutral */
  int32_t neutral;         /* 1: every thruster at neutral (before the first pose, a fail-safe, the end) */
} dualeye_driver_command;

#ifdef __cplusplus
}
#endif

#endif /* DUALEYE_CONTROLLER_PLUGIN_H */
