// The marker's motion in the rendered sequences: a slow drift about a rest pose, shared by the simulator's
// scenarios and the POV-Ray corpus so both move the marker alike.
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dualeye/pose.hpp"

namespace dualeye::sim {

// A slow drift about a rest pose: each translation axis and each angle a sinusoid of its own period, so the
// motion never repeats within a sequence. Angles turn the marker about the camera's y (yaw), x (pitch), z (roll).
struct Sway {
  Eigen::Vector3d rest_mm, amplitude_mm, period_s;
  Eigen::Vector3d angle_amplitude_deg{8, 8, 8}, angle_period_s{7, 9, 6.5};  // yaw, pitch, roll

  Transform operator()(double t) const {
    auto wave = [t](double amplitude, double period) { return amplitude * std::sin(2 * std::numbers::pi * t / period); };
    Transform T;
    for (int k = 0; k < 3; ++k) T.translation_mm[k] = rest_mm[k] + wave(amplitude_mm[k], period_s[k]);
    constexpr double kDegToRad = std::numbers::pi / 180.0;
    const double yaw = wave(angle_amplitude_deg[0], angle_period_s[0]) * kDegToRad;
    const double pitch = wave(angle_amplitude_deg[1], angle_period_s[1]) * kDegToRad;
    const double roll = wave(angle_amplitude_deg[2], angle_period_s[2]) * kDegToRad;
    T.rotation = canonical(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()));
    return T;
  }
};

}  // namespace dualeye::sim
