#include "host/hil/hil_run.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <thread>

#include "engine/stats/quantile.hpp"
#include "host/dock/dock_run.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/dock/dock_world.hpp"
#include "host/hil/command_socket.hpp"
#include "host/hil/rtp_stream.hpp"
#include "dualeye/errors.hpp"

namespace dualeye::hil {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

void summarise_work(HilOutcome& outcome) {
  if (outcome.rows.empty()) return;
  std::vector<double> work;
  for (const HilFrame& row : outcome.rows) work.push_back(row.work_ms);
  outcome.work_ms_median = stats::median(work);
  outcome.work_ms_p95 = stats::quantile(work, 0.95);
  outcome.work_ms_max = *std::max_element(work.begin(), work.end());
}

}  // namespace

HilVehicle::HilVehicle(const dock::DockScenario& scenario, std::uint64_t seed, const HilOptions& options)
    : scenario_(scenario),
      seed_(seed),
      options_(options),
      profile_(dock::dock_vehicle(scenario, dock::DockSettings{})),
      docking_(dock::dock_docking_params(scenario, dock::DockSettings{})),
      world_(scenario, profile_, station_, dock::dock_rod_tip_H_mm(station_, docking_), seed),
      commands_(options.command_port),
      left_(options.host, options.left_port, scenario.scene.rig.left.width_px, scenario.scene.rig.left.height_px,
            scenario.fps),
      right_(options.host, options.right_port, scenario.scene.rig.right.width_px, scenario.scene.rig.right.height_px,
             scenario.fps) {}

void HilVehicle::send(const sim::StereoFrame& images) {
  left_.write(images.left);
  right_.write(images.right);
}

// Frame `frame` out, then the vehicle moved under `volts` to the next one: always the fixed step, however late
// the frame is, as skipping physics to catch up would change the vehicle's motion.
HilFrame HilVehicle::step(int frame, double dt, const std::vector<double>& volts) {
  HilFrame row;
  row.frame = frame;
  row.time_s = frame * dt;
  const Clock::time_point start = Clock::now();
  const dock::WorldFrame shown = world_.render(frame, row.time_s);
  const Clock::time_point rendered = Clock::now();
  send(shown.images);
  const Clock::time_point sent = Clock::now();
  row.truth = shown.truth;
  row.T_W_H = shown.T_W_H;
  row.volts = volts;
  row.rod = world_.rod(row.time_s);
  world_.advance(volts, row.time_s, dt);
  row.render_ms = seconds(rendered - start) * 1000;
  row.send_ms = seconds(sent - rendered) * 1000;
  row.advance_ms = seconds(Clock::now() - sent) * 1000;
  return row;
}

HilOutcome HilVehicle::run(const std::atomic<bool>& stop) {
  HilOutcome outcome;
  outcome.scenario = scenario_.name;
  outcome.seed = seed_;
  outcome.thrusters = profile_.thrusters;
  const double dt = 1.0 / scenario_.fps;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
  const double duration_s = options_.duration_s > 0 ? options_.duration_s : scenario_.duration_s;
  const int max_frames = static_cast<int>(std::ceil(duration_s * scenario_.fps));
  std::vector<double> held(profile_.thrusters.size(), kNeutralVolts);

  // Until the first command the vehicle is held still at its start and that one image is streamed, so that the
  // receiver can lock on before the scenario's clock starts.
  const sim::StereoFrame idle = world_.render(0, 0).images;
  const Clock::time_point start = Clock::now();
  std::optional<Clock::time_point> last_command;
  Clock::time_point deadline = start;
  int frame = 0;
  for (;;) {
    const Clock::time_point now = Clock::now();
    const CommandBatch batch = commands_.drain(held.size());
    outcome.commands_received += batch.received;
    outcome.commands_rejected += batch.rejected;
    if (batch.latest) {
      held = batch.latest->volts;
      last_command = now;
    }
    if (stop) {
      outcome.ended = "signal";
      break;
    }
    if (!last_command && seconds(now - start) > options_.connect_s)
      throw InputError("hil: nothing connected: no command on port " + std::to_string(options_.command_port) +
                       " within " + std::to_string(std::lround(options_.connect_s)) + " s");
    if (last_command && seconds(now - *last_command) > options_.quiet_s) {
      outcome.ended = "quiet";
      break;
    }
    if (frame >= max_frames) {
      outcome.ended = "duration";
      break;
    }

    if (!last_command) {
      send(idle);
    } else {
      outcome.rows.push_back(step(frame++, dt, held));
      outcome.rows.back().work_ms = seconds(Clock::now() - now) * 1000;
    }

    deadline += period;
    if (Clock::now() > deadline) {
      // Late: the next frame goes at once, and the schedule restarts from now rather than sending a burst.
      if (last_command) {
        outcome.rows.back().late = true;
        ++outcome.late_frames;
      }
      deadline = Clock::now();
    } else {
      std::this_thread::sleep_until(deadline);
    }
  }

  outcome.frames = frame;
  outcome.duration_s = frame * dt;
  const dock::DockedAt& docked = world_.docked();
  outcome.docked = docked.docked;
  outcome.time_to_dock_s = docked.time_s;
  if (!outcome.rows.empty())
    outcome.final_error_mm = dock::final_error_mm(docked, outcome.rows.back().truth, docking_.servo);
  summarise_work(outcome);
  return outcome;
}

}  // namespace dualeye::hil
