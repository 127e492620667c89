/* A driver plug-in for test_plugin: keeps the last command it was sent, for the test to query through dlsym.
 * params: "fail=<n>" makes send return n, "null" makes create fail. Built twice: as ABI version 2 (the volts
 * with the axis efforts) and, with EXAMPLE_DRIVER_ABI=1, as a version 1 driver (the volts alone), so both
 * versions are loaded by the tests. */
#include <stdlib.h>
#include <string.h>

#include "dualeye/controller_plugin.h"

#define MAX_THRUSTERS 16

typedef struct example_driver {
  int fail;
} example_driver;

static uint32_t sends = 0;
static uint32_t live = 0;
static uint32_t last_count = 0;
static double last_time = 0;
static double last_volts[MAX_THRUSTERS];
static double last_effort[4];
static int32_t last_neutral = -1; /* -1: a version 1 driver is never told */

#ifndef EXAMPLE_DRIVER_ABI
#define EXAMPLE_DRIVER_ABI DUALEYE_PLUGIN_ABI_VERSION
#endif

uint32_t dualeye_plugin_abi_version(void) { return EXAMPLE_DRIVER_ABI; }

void* dualeye_driver_create(const dualeye_thruster* thrusters, uint32_t thruster_count, const char* params) {
  example_driver* self;
  const char* fail = strstr(params, "fail=");
  (void)thrusters;
  if (thruster_count > MAX_THRUSTERS || strstr(params, "null")) return NULL;
  self = calloc(1, sizeof *self);
  if (!self) return NULL;
  if (fail) self->fail = atoi(fail + strlen("fail="));
  ++live;
  return self;
}

static int record(const example_driver* self, double time_s, const double* volts, uint32_t thruster_count) {
  uint32_t i;
  if (self->fail) return self->fail;
  ++sends;
  last_time = time_s;
  last_count = thruster_count;
  for (i = 0; i < thruster_count; ++i) last_volts[i] = volts[i];
  return 0;
}

#if EXAMPLE_DRIVER_ABI == 1
int dualeye_driver_send(void* handle, double time_s, const double* volts, uint32_t thruster_count) {
  return record(handle, time_s, volts, thruster_count);
}
#else
int dualeye_driver_send_v2(void* handle, const dualeye_driver_command* command) {
  int i;
  const int rc = record(handle, command->time_s, command->volts, command->thruster_count);
  if (rc != 0) return rc;
  for (i = 0; i < 4; ++i) last_effort[i] = command->effort[i];
  last_neutral = command->neutral;
  return 0;
}
#endif

void dualeye_driver_destroy(void* handle) {
  free(handle);
  --live;
}

uint32_t example_driver_sends(void) { return sends; }
uint32_t example_driver_live(void) { return live; }
uint32_t example_driver_last_count(void) { return last_count; }
double example_driver_last_time(void) { return last_time; }
double example_driver_last_volt(uint32_t i) { return i < MAX_THRUSTERS ? last_volts[i] : 0; }
double example_driver_last_effort(uint32_t axis) { return axis < 4 ? last_effort[axis] : 0; }
int32_t example_driver_last_neutral(void) { return last_neutral; }
