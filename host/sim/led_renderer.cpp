#include "host/sim/led_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

#include "host/sim/camera_rays.hpp"

namespace dualeye::sim {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
// A disc's edge pixels (within this many pixels of it, in the metric below) are sub-sampled 4 x 4 for their
// coverage; the others are inside or outside whole. More than a pixel: the barrel distortion makes an edge pixel
// span more angle than one pixel at the centre does.
constexpr float kEdgeZonePx = 1.5f;
constexpr int kSubSamples = 4;
// A glow is drawn out to where it falls under a quarter of a grey level at this exposure.
constexpr double kGlowCutGrey = 0.25;
// How far past the field's edge (as a factor of its normalised radius) a light is still drawn: its glow reaches in.
// Within OpenCV's k1 = -0.1 model's monotonic range (normalised radius 1.83) for the default camera's 1.2.
constexpr double kFieldMargin = 1.3;
// The sensor noise's unit Gaussian table: 4 MB, far more values than a frame's row, so that rows drawn from random
// starts are not seen to repeat.
constexpr std::size_t kNoiseTableSize = std::size_t{1} << 20;
constexpr std::uint64_t kNoiseTableSeed = 0x5EED;

struct Vec3f {
  float x, y, z;
};
inline Vec3f operator-(const Vec3f& a, const Vec3f& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline float dot(const Vec3f& a, const Vec3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3f to_vec3f(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
Vec3f ray(const cv::Mat& rays, int row, int col) {
  const cv::Vec3f& r = rays.at<cv::Vec3f>(row, col);
  return {r[0], r[1], r[2]};
}

// A light's angular offset as image pixels (the focal length times the angle), its vertical part divided by the
// light's stretch: a stretched light is a disc in this metric.
struct LightMetric {
  Vec3f direction, across, up;  // unit: toward the light, and the image's horizontal and vertical there
  float focal_px, inv_stretch;
  float distance_px(const Vec3f& r) const {
    const Vec3f e = r - direction;
    const float h = dot(e, across) * focal_px, v = dot(e, up) * focal_px * inv_stretch;
    return std::sqrt(h * h + v * v);
  }
};

LightMetric light_metric(const SeenLight& light, double focal_px) {
  const Eigen::Vector3d& d = light.direction_cam;
  const Eigen::Vector3d up = image_up(d);
  return {to_vec3f(d), to_vec3f(up.cross(d)), to_vec3f(up), static_cast<float>(focal_px),
          static_cast<float>(1 / light.stretch)};
}

// The share of pixel (row, col) inside a disc of radius_px in the metric: 4 x 4 sub-sample rays, each the pixel's
// ray moved along the ray grid's local derivatives (the lens is smooth over a pixel).
float disc_coverage(const cv::Mat& rays, int row, int col, const LightMetric& m, float radius_px) {
  const int c0 = std::max(col - 1, 0), c1 = std::min(col + 1, rays.cols - 1);
  const int r0 = std::max(row - 1, 0), r1 = std::min(row + 1, rays.rows - 1);
  const Vec3f centre = ray(rays, row, col);
  const Vec3f dx = ray(rays, row, c1) - ray(rays, row, c0), dy = ray(rays, r1, col) - ray(rays, r0, col);
  const float sx = 1.0f / (c1 - c0), sy = 1.0f / (r1 - r0);
  int inside = 0;
  for (int j = 0; j < kSubSamples; ++j)
    for (int i = 0; i < kSubSamples; ++i) {
      const float ox = ((i + 0.5f) / kSubSamples - 0.5f) * sx, oy = ((j + 0.5f) / kSubSamples - 0.5f) * sy;
      const Vec3f r{centre.x + ox * dx.x + oy * dy.x, centre.y + ox * dx.y + oy * dy.y,
                    centre.z + ox * dx.z + oy * dy.z};
      inside += m.distance_px(r) <= radius_px;
    }
  return static_cast<float>(inside) / (kSubSamples * kSubSamples);
}

}  // namespace

LedRenderer::LedRenderer(const LedScene& scene) : scene_(scene) {
  const CameraIntrinsics& cam = scene_.camera;
  if (cam.width_px <= 0 || cam.height_px <= 0 || !(cam.fx_px > 0) || !(cam.fy_px > 0))
    throw std::invalid_argument("LED scene: the camera has no pixels or no focal length");
  led::validate(scene_.marker);
  sub_sample_rays(cam, 1).convertTo(rays_, CV_32FC3);
  field_radius_ = field_radius(cam);
  background_.create(rays_.size(), CV_32FC3);
  const Eigen::Vector3f up = scene_.water.background_up_bgr.cast<float>();
  const Eigen::Vector3f down = scene_.water.background_down_bgr.cast<float>();
  for (int r = 0; r < rays_.rows; ++r)
    for (int c = 0; c < rays_.cols; ++c) {
      // sin(elevation) = -y for a unit ray of a level camera.
      const float t = (1 - rays_.at<cv::Vec3f>(r, c)[1]) / 2;
      const Eigen::Vector3f b = down + (up - down) * t;
      background_.at<cv::Vec3f>(r, c) = {b.x(), b.y(), b.z()};
    }
  std::mt19937_64 noise_rng(kNoiseTableSeed);
  std::normal_distribution<float> gaussian(0, 1);
  noise_table_.resize(kNoiseTableSize);
  for (float& n : noise_table_) n = gaussian(noise_rng);
  std::mt19937_64 rng(scene_.sun.layout_seed);
  std::uniform_real_distribution<double> across(0.05 * cam.width_px, 0.95 * cam.width_px), width(0.5, 1.5),
      phase(0, kTwoPi);
  for (int k = 0; k < scene_.sun.count; ++k)
    shafts_.push_back({across(rng), width(rng) * scene_.sun.width_px, phase(rng)});
}

// Each shaft is a line in the water parallel to the direction toward the sun; its image passes through that
// direction's vanishing point V above the image. A pixel (u, v) lies on the shaft that crosses the top row at
// s = V_u + (u - V_u) (0 - V_v) / (v - V_v), so the shafts are a function of s alone, tabulated per frame, and
// they widen down the image as perspective widens them. A pan moves them with V.
void LedRenderer::add_sun_rays(const LedView& view, cv::Mat& radiance) const {
  const SunRays& sun = scene_.sun;
  if (shafts_.empty()) return;
  const auto [vu, vv] = sun_vanishing_point(view.camera_pan_deg);
  const double pan_shift = vu - sun_vanishing_point(0).first;
  const double s_lo = std::min(0.0, vu) - 2, s_hi = std::max<double>(radiance.cols, vu) + 2;
  std::vector<float> table(static_cast<std::size_t>(s_hi - s_lo) + 1);
  const double t = view.time_s;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double s = s_lo + static_cast<double>(i);
    double sum = 0;
    for (const Shaft& k : shafts_) {
      const double centre = k.top_px + pan_shift + sun.drift_px * std::sin(kTwoPi * t / sun.period_s + k.phase);
      const double flicker = 0.8 + 0.2 * std::sin(kTwoPi * 0.37 * t + 3 * k.phase);
      const double x = (s - centre) / k.half_width_px;
      sum += flicker * std::exp(-x * x);
    }
    table[i] = static_cast<float>(sum * sun.radiance);
  }
  const cv::Vec3f colour(sun.colour_bgr.x(), sun.colour_bgr.y(), sun.colour_bgr.z());
  for (int v = 0; v < radiance.rows; ++v) {
    const float fade = static_cast<float>(std::exp(-v / sun.fade_px));
    const double k = -vv / (v - vv);
    cv::Vec3f* row = radiance.ptr<cv::Vec3f>(v);
    for (int u = 0; u < radiance.cols; ++u) {
      const double s = vu + (u - vu) * k;
      row[u] += colour * (table[static_cast<std::size_t>(s - s_lo + 0.5)] * fade);
    }
  }
}

std::pair<double, double> LedRenderer::sun_vanishing_point(double camera_pan_deg) const {
  const SunRays& sun = scene_.sun;
  const double e = sun.elevation_deg * std::numbers::pi / 180, a = sun.azimuth_deg * std::numbers::pi / 180;
  Eigen::Vector3d d = T_cam_world(camera_pan_deg).rotation *
                      Eigen::Vector3d(std::cos(e) * std::sin(a), -std::sin(e), std::cos(e) * std::cos(a));
  // The sun behind the camera: its shafts come down nearly parallel, as from a vanishing point far above.
  d.z() = std::max(d.z(), 0.05);
  const CameraIntrinsics& cam = scene_.camera;
  return {cam.cx_px + cam.fx_px * d.x() / d.z(), std::min(cam.cy_px + cam.fy_px * d.y() / d.z(), -50.0)};
}

void LedRenderer::add_light(const SeenLight& light, cv::Mat& radiance) const {
  const Eigen::Vector3d& d = light.direction_cam;
  // A light well outside the field is not drawn (its glow would barely reach in, and the lens model cannot place it).
  if (std::hypot(d.x() / d.z(), d.y() / d.z()) > kFieldMargin * field_radius_) return;
  const CameraIntrinsics& cam = scene_.camera;
  const double focal = cam.fx_px;
  const std::vector<cv::Point3d> points{{d.x(), d.y(), d.z()}};
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(cam), cv::Mat(cam.distortion),
                    pixels);
  const double radius_px = light.radius_rad * focal;
  const double peak = light.glow_bgr.maxCoeff() * scene_.sensor.gain * 255 / kGlowCutGrey;
  const double reach = radius_px + light.glow_width_px * std::log(std::max(peak, 1.0)) + 2;
  const int c0 = std::max(0, static_cast<int>(std::floor(pixels[0].x - reach)));
  const int c1 = std::min(radiance.cols - 1, static_cast<int>(std::ceil(pixels[0].x + reach)));
  const int r0 = std::max(0, static_cast<int>(std::floor(pixels[0].y - reach * light.stretch)));
  const int r1 = std::min(radiance.rows - 1, static_cast<int>(std::ceil(pixels[0].y + reach * light.stretch)));
  const LightMetric metric = light_metric(light, focal);
  const float radius = static_cast<float>(radius_px), inv_width = static_cast<float>(1 / light.glow_width_px);
  const cv::Vec3f disc(light.disc_bgr.x(), light.disc_bgr.y(), light.disc_bgr.z());
  const cv::Vec3f glow(light.glow_bgr.x(), light.glow_bgr.y(), light.glow_bgr.z());
  for (int r = r0; r <= r1; ++r) {
    cv::Vec3f* row = radiance.ptr<cv::Vec3f>(r);
    for (int c = c0; c <= c1; ++c) {
      const float distance = metric.distance_px(ray(rays_, r, c));
      float coverage = distance <= radius ? 1.0f : 0.0f;
      if (std::abs(distance - radius) < kEdgeZonePx) coverage = disc_coverage(rays_, r, c, metric, radius);
      row[c] += disc * coverage + glow * std::exp(-std::max(distance - radius, 0.0f) * inv_width);
    }
  }
}

cv::Mat LedRenderer::render(const LedView& view, std::uint64_t noise_seed) const {
  cv::Mat radiance = background_.clone();
  add_sun_rays(view, radiance);
  for (const SeenLight& light : seen_lights(scene_, view)) add_light(light, radiance);
  // Each row's noise is a stretch of the Gaussian table from a random start: drawing 1.4 million Gaussian numbers
  // a frame would cost more than the rest of the frame.
  std::mt19937_64 rng(noise_seed);
  const int values = radiance.cols * 3;
  std::uniform_int_distribution<std::size_t> start(0, noise_table_.size() - values);
  const float scale = static_cast<float>(255 * scene_.sensor.gain);
  const float sigma = static_cast<float>(scene_.sensor.noise_sigma);
  cv::Mat frame(radiance.size(), CV_8UC3);
  for (int r = 0; r < radiance.rows; ++r) {
    const float* in = radiance.ptr<float>(r);
    const float* noise = noise_table_.data() + start(rng);
    std::uint8_t* out = frame.ptr<std::uint8_t>(r);
    for (int i = 0; i < values; ++i)
      out[i] = static_cast<std::uint8_t>(std::clamp(in[i] * scale + sigma * noise[i], 0.0f, 255.0f) + 0.5f);
  }
  return frame;
}

}  // namespace dualeye::sim
