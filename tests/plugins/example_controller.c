/* A controller plug-in for test_plugin: the papers' surge P law (eq. 1) on every thruster, v = kp (x_d - x) + 2.5,
 * left unclamped so that the host's clamping shows. It records what it was given, for the test to query.
 * params: "kp=<V/mm>" (default 0.02), "fail=<n>" (command returns n), "fail_after=<k>" (the first k commands
 * succeed, the later ones return 4), "nan" (writes NaN), "null" (create fails). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dualeye/controller_plugin.h"

typedef struct example_controller {
  double kp;
  int fail;
  int nan;
  long fail_after; /* < 0: never */
  long commands;
  uint32_t thruster_count;
} example_controller;

static uint32_t calls = 0;
static uint32_t live = 0;
static uint32_t created_count = 0;
static char first_name[64] = "";
static char last_params[128] = "";
static dualeye_control_input last_input;

static const char* find_value(const char* params, const char* key) {
  const char* at = strstr(params, key);
  return at ? at + strlen(key) : NULL;
}

uint32_t dualeye_plugin_abi_version(void) { return DUALEYE_PLUGIN_ABI_VERSION; }

void* dualeye_controller_create(const dualeye_thruster* thrusters, uint32_t thruster_count, const char* params) {
  example_controller* self;
  const char* value;
  if (strstr(params, "null")) return NULL;
  self = calloc(1, sizeof *self);
  if (!self) return NULL;
  self->kp = 0.02;
  self->fail_after = -1;
  if ((value = find_value(params, "fail_after="))) self->fail_after = strtol(value, NULL, 10);
  if ((value = find_value(params, "kp="))) self->kp = strtod(value, NULL);
  if ((value = find_value(params, "fail="))) self->fail = atoi(value);
  self->nan = strstr(params, "nan") != NULL;
  self->thruster_count = thruster_count;
  /* The strings are only valid during this call: copy what is kept. */
  created_count = thruster_count;
  first_name[0] = '\0';
  if (thruster_count > 0) strncat(first_name, thrusters[0].name, sizeof first_name - 1);
  last_params[0] = '\0';
  strncat(last_params, params, sizeof last_params - 1);
  ++live;
  return self;
}

int dualeye_controller_command(void* handle, const dualeye_control_input* in, double* volts) {
  example_controller* self = handle;
  uint32_t i;
  double v = 2.5;
  ++calls;
  last_input = *in;
  if (self->fail) return self->fail;
  if (self->fail_after >= 0 && self->commands++ >= self->fail_after) return 4;
  if (in->pose_valid && !in->open_loop) v = self->kp * (in->setpoint[0] - in->pose[0]) + 2.5;
  for (i = 0; i < in->thruster_count; ++i) volts[i] = v;
  if (self->nan) volts[in->thruster_count - 1] = NAN;
  return 0;
}

void dualeye_controller_destroy(void* handle) {
  free(handle);
  --live;
}

/* For the test, through dlsym. */
uint32_t example_controller_calls(void) { return calls; }
uint32_t example_controller_live(void) { return live; }
uint32_t example_controller_thruster_count(void) { return created_count; }
const char* example_controller_first_name(void) { return first_name; }
const char* example_controller_params(void) { return last_params; }
const dualeye_control_input* example_controller_last_input(void) { return &last_input; }
