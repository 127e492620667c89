/* A thruster controller plug-in for dualeye, built against the installed header alone: a PD law on each axis
 * (x, y, z, yaw of the marker in the vehicle frame H), mixed onto the vehicle's thrusters by least squares, with
 * the dead band jumped over. Load it with
 *     control: {law: plugin, plugin: {path: /path/to/p_controller.so, params: "kp=0.008 kd=0.0045"}}
 * params: kp (effort per mm, or per degree for yaw), kd (effort per mm/s): the same on every axis.
 *
 * Effort is the share (-1..1) of what the thrusters can push along an axis: positive pushes the vehicle along
 * +x (forward), +y (starboard), +z (down), +yaw (clockwise seen from above). The marker ahead by more than the
 * setpoint (pose x > setpoint x) asks for positive x effort, as the papers' v = kp (x_d - x) + 2.5 does. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dualeye/controller_plugin.h"

enum { AXES = 4, MAX_THRUSTERS = 16 };

typedef struct p_controller {
  uint32_t count;
  dualeye_thruster thrusters[MAX_THRUSTERS]; /* copied: the host's array lives only during create */
  double mixing[MAX_THRUSTERS][AXES];        /* thrusts (N) per unit wrench along each axis: B^T (B B^T)^-1 */
  double capacity[AXES];                     /* largest wrench along each axis alone within the thrust limits */
  double kp, kd;
  double last_error[AXES];
  int has_last;
} p_controller;

/* Solves the 4x4 system m x = b in place by Gaussian elimination with partial pivoting; 0 when singular. */
static int solve4(double m[AXES][AXES], double b[AXES]) {
  for (int col = 0; col < AXES; ++col) {
    int pivot = col;
    for (int row = col + 1; row < AXES; ++row)
      if (fabs(m[row][col]) > fabs(m[pivot][col])) pivot = row;
    if (fabs(m[pivot][col]) < 1e-12) return 0;
    for (int k = 0; k < AXES; ++k) {
      double t = m[col][k];
      m[col][k] = m[pivot][k];
      m[pivot][k] = t;
    }
    double t = b[col];
    b[col] = b[pivot];
    b[pivot] = t;
    for (int row = col + 1; row < AXES; ++row) {
      const double f = m[row][col] / m[col][col];
      for (int k = col; k < AXES; ++k) m[row][k] -= f * m[col][k];
      b[row] -= f * b[col];
    }
  }
  for (int row = AXES - 1; row >= 0; --row) {
    for (int k = row + 1; k < AXES; ++k) b[row] -= m[row][k] * b[k];
    b[row] /= m[row][row];
  }
  return 1;
}

/* mixing = B^T (B B^T)^-1 with B[axis][thruster] = effect; capacity from each axis's unit-wrench thrusts. */
static int build_mixing(p_controller* self) {
  for (int axis = 0; axis < AXES; ++axis) {
    double bbt[AXES][AXES] = {{0}};
    double unit[AXES] = {0};
    for (int r = 0; r < AXES; ++r)
      for (int c = 0; c < AXES; ++c)
        for (uint32_t i = 0; i < self->count; ++i)
          bbt[r][c] += self->thrusters[i].effect[r] * self->thrusters[i].effect[c];
    unit[axis] = 1;
    if (!solve4(bbt, unit)) return 0; /* the layout cannot push along every axis */
    double scale = INFINITY;
    for (uint32_t i = 0; i < self->count; ++i) {
      double thrust = 0;
      for (int r = 0; r < AXES; ++r) thrust += self->thrusters[i].effect[r] * unit[r];
      self->mixing[i][axis] = thrust;
      const double limit = thrust >= 0 ? self->thrusters[i].max_thrust_n : self->thrusters[i].max_reverse_thrust_n;
      if (fabs(thrust) > 1e-12 && limit / fabs(thrust) < scale) scale = limit / fabs(thrust);
    }
    self->capacity[axis] = isfinite(scale) ? scale : 0;
  }
  return 1;
}

/* Thrust (N) to volts: 2.5 V neutral, below it pushes along the thruster's positive direction; a non-zero thrust
 * starts at the dead band's edge, so a small request moves the vehicle. */
static double volts_for(const dualeye_thruster* t, double thrust_n) {
  if (thrust_n == 0) return 2.5;
  const double limit = thrust_n > 0 ? t->max_thrust_n : t->max_reverse_thrust_n;
  double share = fabs(thrust_n) / limit;
  if (share > 1) share = 1;
  const double offset = t->dead_band_v + (2.5 - t->dead_band_v) * share;
  return thrust_n > 0 ? 2.5 - offset : 2.5 + offset;
}

static double param(const char* params, const char* key, double fallback) {
  const char* at = strstr(params, key);
  return at ? strtod(at + strlen(key), NULL) : fallback;
}

uint32_t dualeye_plugin_abi_version(void) { return DUALEYE_PLUGIN_ABI_VERSION; }

void* dualeye_controller_create(const dualeye_thruster* thrusters, uint32_t thruster_count, const char* params) {
  if (thruster_count == 0 || thruster_count > MAX_THRUSTERS) return NULL;
  p_controller* self = calloc(1, sizeof *self);
  if (!self) return NULL;
  self->count = thruster_count;
  memcpy(self->thrusters, thrusters, thruster_count * sizeof *thrusters);
  for (uint32_t i = 0; i < thruster_count; ++i) self->thrusters[i].name = NULL; /* not kept past this call */
  self->kp = param(params, "kp=", 0.008);
  self->kd = param(params, "kd=", 0.0045);
  if (!build_mixing(self)) {
    free(self);
    return NULL;
  }
  return self;
}

int dualeye_controller_command(void* handle, const dualeye_control_input* in, double* volts) {
  p_controller* self = handle;
  double effort[AXES];
  for (int axis = 0; axis < AXES; ++axis) effort[axis] = in->feedforward[axis];
  if (in->pose_valid && !in->open_loop) {
    for (int axis = 0; axis < AXES; ++axis) {
      const double error = in->pose[axis] - in->setpoint[axis];
      const double rate = self->has_last && in->dt_s > 0 ? (error - self->last_error[axis]) / in->dt_s : 0;
      effort[axis] += self->kp * error + self->kd * rate;
      self->last_error[axis] = error;
    }
    self->has_last = 1;
  } else {
    self->has_last = 0; /* no derivative kick across a gap in the poses */
  }
  /* Each axis's effort as a wrench, mixed onto the thrusters, then scaled down together if any passes its limit. */
  double thrust[MAX_THRUSTERS];
  double over = 1;
  for (uint32_t i = 0; i < self->count; ++i) {
    thrust[i] = 0;
    for (int axis = 0; axis < AXES; ++axis) {
      const double e = effort[axis] > 1 ? 1 : effort[axis] < -1 ? -1 : effort[axis];
      thrust[i] += self->mixing[i][axis] * e * self->capacity[axis];
    }
    const double limit = thrust[i] >= 0 ? self->thrusters[i].max_thrust_n : self->thrusters[i].max_reverse_thrust_n;
    if (fabs(thrust[i]) / limit > over) over = fabs(thrust[i]) / limit;
  }
  for (uint32_t i = 0; i < in->thruster_count; ++i) volts[i] = volts_for(&self->thrusters[i], thrust[i] / over);
  return 0;
}

void dualeye_controller_destroy(void* handle) { free(handle); }
