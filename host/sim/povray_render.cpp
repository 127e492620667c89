// Rendering the corpus: one `povray` run per camera in a work folder that doubles as a cache, the PNGs read back
// and given sensor noise.
#include "host/sim/povray.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "dualeye/errors.hpp"

extern char** environ;

namespace dualeye::sim {
namespace {

namespace fs = std::filesystem;

// 64-bit FNV-1a: a stable name for the cache entry. Collisions cannot return a wrong image: a hit also compares
// the stored scene text and options in full.
std::string hash_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char ch : text) h = (h ^ ch) * 0x100000001b3ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// POV-Ray's options for one camera's render, as an INI file (the image size, sampling, gamma, PNG output).
std::string render_options(const PovCondition& c, const CameraIntrinsics& k) {
  std::ostringstream out;
  out << "Width=" << k.width_px << "\nHeight=" << k.height_px << "\nOutput_File_Type=N\nBits_Per_Color=8\n"
      << "File_Gamma=" << c.file_gamma << "\nDisplay=off\nVerbose=off\n";
  if (c.antialias_threshold > 0)
    out << "Antialias=on\nSampling_Method=2\nJitter=off\nAntialias_Threshold=" << c.antialias_threshold
        << "\nAntialias_Depth=" << c.antialias_depth << '\n';
  else
    out << "Antialias=off\n";
  return out.str();
}

std::string io_options(const std::string& stem) {
  return "Input_File_Name=" + stem + ".pov\nOutput_File_Name=" + stem + ".png\n";
}

bool read_file(const fs::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw InputError("povray: cannot write " + path.string());
}

void move_file(const fs::path& from, const fs::path& to) {
  std::error_code error;
  fs::rename(from, to, error);
  if (error) throw InputError("povray: cannot move " + from.string() + " to " + to.string() + ": " + error.message());
}

// POV-Ray's diagnosis in what it printed: its first "Error" line with the lines it wraps onto (they start with a
// space), else its last line.
std::string diagnosis(const fs::path& log_path) {
  std::string text;
  read_file(log_path, text);
  std::istringstream in(text);
  std::string line, last, error;
  bool in_error = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (in_error && line[0] == ' ') {
      error += line;
      continue;
    }
    in_error = error.empty() && line.find("Error") != std::string::npos;
    if (in_error) error = line;
    last = line;
  }
  if (!error.empty()) return error;
  return last.empty() ? "it printed nothing" : last;
}

std::string povray_executable() {
  const char* env = std::getenv("DUALEYE_POVRAY");
  if (env == nullptr || *env == '\0') return "povray";
  const std::string exe = env;
  // A path is taken from where the caller stands, not from work_dir, where povray runs.
  return exe.find('/') == std::string::npos ? exe : fs::absolute(exe).string();
}

// Starts `povray <stem>.ini` in work_dir, its output into <stem>.log; returns its process id.
pid_t start_povray(const fs::path& work_dir, const std::string& stem) {
  const std::string exe = povray_executable(), ini = stem + ".ini", log = stem + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, work_dir.c_str());
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv = {const_cast<char*>(exe.c_str()), const_cast<char*>(ini.c_str()), nullptr};
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0)
    throw InputError("povray: cannot run '" + exe + "': " + std::strerror(spawn_error) +
                     " (install Debian's povray or name it in DUALEYE_POVRAY)");
  return pid;
}

int wait_exit_status(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// One camera's image in the cache: named by the hash of its scene text and options, valid only beside exactly
// those texts.
struct CacheEntry {
  std::string stem, scene, options;
  CacheEntry(const std::string& scene_text, const std::string& render_options)
      : stem("pov-" + hash_hex(scene_text + '\0' + render_options)), scene(scene_text), options(render_options) {}

  cv::Mat lookup(const fs::path& dir) const {
    std::string stored_scene, stored_ini;
    if (!read_file(dir / (stem + ".pov"), stored_scene) || stored_scene != scene ||
        !read_file(dir / (stem + ".ini"), stored_ini) || stored_ini != options + io_options(stem))
      return {};
    return cv::imread((dir / (stem + ".png")).string(), cv::IMREAD_COLOR);
  }
};

// A render into the cache under a temporary stem of its own, renamed at the end, so that concurrent runs never
// read a half-written entry.
struct PendingRender {
  const CacheEntry* entry;
  std::string tmp;
  pid_t pid;

  PendingRender(const fs::path& dir, const CacheEntry& e) : entry(&e) {
    static std::atomic<int> counter{0};
    tmp = e.stem + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
    write_file(dir / (tmp + ".pov"), e.scene);
    write_file(dir / (tmp + ".ini"), e.options + io_options(tmp));
    pid = start_povray(dir, tmp);
  }

  // exit_status: povray's, already waited for.
  cv::Mat finish(const fs::path& dir, int exit_status) const {
    if (exit_status != 0 || !fs::exists(dir / (tmp + ".png")))
      throw InputError("povray failed on " + (dir / (tmp + ".pov")).string() + ": " + diagnosis(dir / (tmp + ".log")));
    // The image first: an entry whose texts are missing or old is a miss, never a wrong hit.
    move_file(dir / (tmp + ".png"), dir / (entry->stem + ".png"));
    write_file(dir / (tmp + ".ini"), entry->options + io_options(entry->stem));
    move_file(dir / (tmp + ".ini"), dir / (entry->stem + ".ini"));
    move_file(dir / (tmp + ".pov"), dir / (entry->stem + ".pov"));
    std::error_code ignored;  // a leftover log is harmless
    fs::remove(dir / (tmp + ".log"), ignored);
    cv::Mat image = entry->lookup(dir);
    if (image.empty()) throw InputError("povray: cannot read its image " + (dir / (entry->stem + ".png")).string());
    return image;
  }
};

// POV-Ray's images are noiseless; a camera's are not. Gaussian noise keeps the corpus from being unrealistically
// clean (a tracker tuned on noise-free edges would be measured too kindly).
void add_sensor_noise(cv::Mat& image, double sigma, cv::RNG& rng) {
  if (sigma <= 0) return;
  cv::Mat noisy, noise(image.size(), CV_32FC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  image.convertTo(noisy, CV_32FC3);
  noisy += noise;
  noisy.convertTo(image, CV_8UC3);  // rounds and saturates
}

}  // namespace

StereoFrame render_povray(const PovCondition& c, const PovSetup& s, const Transform& T_cam_marker, std::uint64_t seed,
                          const std::string& work_dir) {
  std::error_code error;
  fs::create_directories(work_dir, error);
  if (error) throw InputError("povray: cannot create its work folder " + work_dir + ": " + error.message());
  const fs::path dir = fs::absolute(work_dir);
  const CameraIntrinsics* intrinsics[2] = {&s.rig.left, &s.rig.right};
  std::vector<CacheEntry> entries;
  cv::Mat images[2];
  for (int camera = 0; camera < 2; ++camera) {
    entries.emplace_back(povray_scene_text(c, s, T_cam_marker, camera), render_options(c, *intrinsics[camera]));
    images[camera] = entries.back().lookup(dir);
  }
  // The two cameras render side by side: povray spends most of a small image's time waiting, not tracing.
  std::vector<PendingRender> pending;
  std::vector<int> exit_status;
  try {
    for (int camera = 0; camera < 2; ++camera)
      if (images[camera].empty()) pending.emplace_back(dir, entries[camera]);
  } catch (...) {
    for (const PendingRender& p : pending) wait_exit_status(p.pid);
    throw;
  }
  for (const PendingRender& p : pending) exit_status.push_back(wait_exit_status(p.pid));
  for (std::size_t i = 0; i < pending.size(); ++i)
    images[pending[i].entry == &entries[0] ? 0 : 1] = pending[i].finish(dir, exit_status[i]);

  cv::RNG rng(seed);
  for (int camera = 0; camera < 2; ++camera) {
    const CameraIntrinsics& k = *intrinsics[camera];
    if (images[camera].cols != k.width_px || images[camera].rows != k.height_px)
      throw InputError("povray: image of " + c.name + " is " + std::to_string(images[camera].cols) + "x" +
                       std::to_string(images[camera].rows) + ", not the rig's size");
    add_sensor_noise(images[camera], c.noise_sigma, rng);
  }
  return {images[0], images[1]};
}

void render_povray_sequence(const PovCondition& c, const PovSetup& s, int frames, std::uint64_t seed,
                            const std::string& work_dir, const std::function<void(const SequenceFrame&)>& sink) {
  for (int f = 0; f < frames; ++f) {
    SequenceFrame frame;
    frame.index = f;
    frame.time_s = f / c.fps;
    frame.T_cam_marker = c.T_cam_marker(frame.time_s);
    frame.images = render_povray(c, s, frame.T_cam_marker, frame_seed(seed, f), work_dir);
    sink(frame);
  }
}

}  // namespace dualeye::sim
