#include "host/cli/render_led.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "dualeye/errors.hpp"
#include "host/files/calibration_file.hpp"
#include "host/files/led_marker_file.hpp"
#include "host/io/image_file.hpp"
#include "host/io/output_dir.hpp"
#include "host/io/progress.hpp"
#include "host/sim/led_sequences.hpp"

namespace dualeye::cli {
namespace {

std::vector<const sim::LedCondition*> parse_conditions(const std::string& names) {
  std::vector<const sim::LedCondition*> conditions;
  if (names == "all") {
    for (const sim::LedCondition& c : sim::led_conditions()) conditions.push_back(&c);
    return conditions;
  }
  std::stringstream list(names);
  std::string name;
  while (std::getline(list, name, ',')) {
    if (name.empty()) throw UsageError("render: --led: an empty condition name in '" + names + "'");
    try {
      conditions.push_back(&sim::find_led_condition(name));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("render: --led: ") + e.what());
    }
  }
  if (conditions.empty()) throw UsageError("render: --led: no condition named");
  return conditions;
}

// truth.csv: the frame's time, whether the marker is in it, the true T_cam_marker (mm; the rotation as a quaternion,
// w >= 0), the camera's pan, and each light's distorted pixel and whether it is seen (in view and lit).
class TruthCsv {
 public:
  TruthCsv(const std::filesystem::path& path, const led::LedMarker& marker)
      : path_(path.string()), file_(std::fopen(path_.c_str(), "w"), &std::fclose) {
    if (!file_) throw InputError(path_ + ": cannot write");
    std::fprintf(file_.get(),
                 "frame,time_s,marker_in_view,marker_complete,lights_in_view,lights_on,x_mm,y_mm,z_mm,"
                 "qw,qx,qy,qz,camera_pan_deg");
    for (const led::Led& led : marker.leds)
      std::fprintf(file_.get(), ",%s_u_px,%s_v_px,%s_seen", led.name.c_str(), led.name.c_str(), led.name.c_str());
    std::fprintf(file_.get(), "\n");
  }

  void write(const sim::LedFrame& f) {
    const Eigen::Quaterniond q = canonical(f.view.T_cam_marker.rotation);
    const Eigen::Vector3d& t = f.view.T_cam_marker.translation_mm;
    std::fprintf(file_.get(), "%d,%.6f,%d,%d,%d,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", f.index, f.view.time_s,
                 f.truth.marker_in_view, f.truth.marker_complete, f.truth.lights_in_view, f.view.lights_on, t.x(),
                 t.y(), t.z(), q.w(), q.x(), q.y(), q.z(), f.view.camera_pan_deg);
    for (const sim::LedLightTruth& light : f.truth.lights)
      std::fprintf(file_.get(), ",%.4f,%.4f,%d", light.pixel.x(), light.pixel.y(), light.in_view && light.lit);
    std::fprintf(file_.get(), "\n");
  }

  void finish() {
    if (std::fflush(file_.get()) != 0 || std::ferror(file_.get())) throw InputError(path_ + ": cannot write");
  }

 private:
  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
};

void render_condition(const sim::LedCondition& condition, const std::filesystem::path& dir, int frames,
                      std::uint64_t seed) {
  make_output_dir(dir);
  // The camera's calibration and the marker beside the frames, so that `ledtrack --calib calib.yml --marker
  // leds.yml` reads exactly what the frames were rendered with.
  save_mono_calibration(condition.scene.camera, (dir / "calib.yml").string());
  save_led_marker(condition.scene.marker, (dir / "leds.yml").string());
  const sim::LedSequence sequence(condition, frames);
  TruthCsv truth(dir / "truth.csv", condition.scene.marker);
  Progress progress("render " + condition.name, sequence.frames());
  for (int k = 0; k < sequence.frames(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    write_image_file((dir / name).string(), sequence.render(k, seed));
    truth.write(sequence.frame(k));
    progress.update(k + 1);
  }
  truth.finish();
  progress.finish(sequence.frames());
}

}  // namespace

int run_render_led(const std::string& conditions, const std::string& out, int frames, std::uint64_t seed) {
  for (const sim::LedCondition* c : parse_conditions(conditions))
    render_condition(*c, std::filesystem::path(out) / c->name, frames, seed);
  return 0;
}

}  // namespace dualeye::cli
