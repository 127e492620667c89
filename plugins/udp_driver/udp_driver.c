/* dualeye_udp_driver: the generic bridge to a thruster board (a microcontroller driving 0-5 V thruster inputs, a
 * bench logger, `dualeye hil`'s simulated vehicle) over UDP. Built against ABI version 1 on purpose: it proves
 * that version 1 drivers keep loading, and a board that takes volts needs nothing more.
 *
 * params (control.driver.params): "endpoint=HOST:PORT", HOST an IPv4 address in dotted form, PORT 1..65535.
 * Required; anything else in params makes create return NULL (dualeye then stops with one line naming
 * control.driver.path).
 *
 * Each dualeye_driver_send sends one datagram to the endpoint: one JSON object on one line, ended by "\n",
 *     {"time_s":12.366667,"volts":[2.5,2.31,2.5,2.74]}
 * time_s: the loop's time of the command (s); volts: one per thruster in the vehicle profile's order, 0..5 V,
 * 2.5 V neutral. Numbers are printed with %.17g, so they parse back to the very doubles sent.
 *
 * A datagram that the OS drops (no listener: ICMP port unreachable; a full socket buffer) is not a failure: UDP
 * promises no delivery, and the receiver must fail safe on silence anyway. send fails (non-zero) only for a
 * non-finite volt, which has no JSON form, or a socket error that means the endpoint cannot be reached at all. */
#define _POSIX_C_SOURCE 200112L

#include <arpa/inet.h>
#include <errno.h>
#include <math.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "dualeye/controller_plugin.h"

#define MAX_THRUSTERS 64
/* Per volt: a sign, 17 digits, a point, "e-308" and a comma; plus the braces, keys and time. */
#define DATAGRAM_BYTES (64 + MAX_THRUSTERS * 26)

typedef struct udp_driver {
  int socket_fd;
  struct sockaddr_in endpoint;
} udp_driver;

/* "endpoint=HOST:PORT" and nothing else; 0 on success. */
static int parse_params(const char* params, struct sockaddr_in* out) {
  static const char key[] = "endpoint=";
  char host[64];
  const char* value;
  const char* colon;
  char* end;
  long port;
  size_t host_len;
  if (!params || strncmp(params, key, sizeof key - 1) != 0) return -1;
  value = params + sizeof key - 1;
  colon = strrchr(value, ':');
  if (!colon) return -1;
  host_len = (size_t)(colon - value);
  if (host_len == 0 || host_len >= sizeof host) return -1;
  memcpy(host, value, host_len);
  host[host_len] = '\0';
  errno = 0;
  port = strtol(colon + 1, &end, 10);
  if (errno != 0 || end == colon + 1 || *end != '\0' || port < 1 || port > 65535) return -1;
  memset(out, 0, sizeof *out);
  out->sin_family = AF_INET;
  out->sin_port = htons((unsigned short)port);
  return inet_pton(AF_INET, host, &out->sin_addr) == 1 ? 0 : -1;
}

uint32_t dualeye_plugin_abi_version(void) { return 1u; }

void* dualeye_driver_create(const dualeye_thruster* thrusters, uint32_t thruster_count, const char* params) {
  udp_driver* self;
  (void)thrusters;
  if (thruster_count == 0 || thruster_count > MAX_THRUSTERS) return NULL;
  self = calloc(1, sizeof *self);
  if (!self) return NULL;
  if (parse_params(params, &self->endpoint) != 0) {
    free(self);
    return NULL;
  }
  self->socket_fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (self->socket_fd < 0) {
    free(self);
    return NULL;
  }
  return self;
}

int dualeye_driver_send(void* handle, double time_s, const double* volts, uint32_t thruster_count) {
  const udp_driver* self = handle;
  char line[DATAGRAM_BYTES];
  size_t used;
  uint32_t i;
  if (thruster_count > MAX_THRUSTERS || !isfinite(time_s)) return 1;
  used = (size_t)snprintf(line, sizeof line, "{\"time_s\":%.17g,\"volts\":[", time_s);
  for (i = 0; i < thruster_count; ++i) {
    if (!isfinite(volts[i])) return 1;
    used += (size_t)snprintf(line + used, sizeof line - used, "%s%.17g", i ? "," : "", volts[i]);
  }
  used += (size_t)snprintf(line + used, sizeof line - used, "]}\n");
  if (sendto(self->socket_fd, line, used, MSG_DONTWAIT, (const struct sockaddr*)&self->endpoint,
             sizeof self->endpoint) >= 0)
    return 0;
  return errno == ECONNREFUSED || errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS ? 0 : 1;
}

void dualeye_driver_destroy(void* handle) {
  udp_driver* self = handle;
  close(self->socket_fd);
  free(self);
}
