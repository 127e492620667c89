// The bad-input matrix: malformed files, sources and arguments of every kind a careless user or an attacker
// gives the binary, each with the exit code the contract asks (2 usage, config, marker, calibration; 3
// unreadable or inconsistent input). Every row must end within the time limit, by exit rather than a signal,
// with exactly one line on stderr besides progress lines: the `dualeye:` line, naming what was wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::ScratchDir;

struct Row {
  std::string name;   // the row's name in the failure report
  std::string args;   // {seq}: a rendered 3-frame sequence; {tmp}: the generated files; {repro}: tests/data/repro
  int code;           // expected exit code
  std::string named;  // the error line contains this
};

std::string replaced(std::string text, const std::string& token, const std::string& value) {
  for (auto at = text.find(token); at != std::string::npos; at = text.find(token, at + value.size()))
    text.replace(at, token.size(), value);
  return text;
}

std::string bytes_of(const std::string& path) { return test::read_text(path); }

// PNG chunks carry a CRC; a PNG whose header claims 20000 x 20000 pixels but holds no data is what a fuzzer or a
// broken camera gives.
std::string png_claiming(int width, int height, const std::string& real_png) {
  std::string png = real_png.substr(0, 33);  // signature and the IHDR chunk
  for (int i = 0; i < 4; ++i) {
    png[16 + i] = static_cast<char>((width >> (24 - 8 * i)) & 0xff);
    png[20 + i] = static_cast<char>((height >> (24 - 8 * i)) & 0xff);
  }
  return png + real_png.substr(33, 64);
}

std::string ros_example(const std::string& file);

class BadInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    seq_ = new ScratchDir("bad-inputs-seq");
    tmp_ = new ScratchDir("bad-inputs-tmp");
    const auto r = test::run_dualeye("render --scenario pool --frames 3 --out '" + seq_->path().string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    make_files();
  }
  static void TearDownTestSuite() {
    delete seq_;
    delete tmp_;
  }

  // Every generated input, written once: files that need no sequence of their own and sequences that do.
  static void make_files() {
    const ScratchDir& t = *tmp_;
    const std::string calib = bytes_of(*seq_ / "calib.yml"), png = bytes_of(*seq_ / "left/0000.png");
    test::write_text(t / "deep.yml", "M1: " + std::string(100000, '['));
    std::string braces, tags;
    for (int i = 0; i < 100000; ++i) braces += "{\"a\":", tags += "<a>";
    test::write_text(t / "deep.json", braces);
    test::write_text(t / "deep.xml", "<?xml version=\"1.0\"?>\n<opencv_storage>" + tags);
    test::write_text(t / "big.yml", "# " + std::string(2 << 20, 'x') + "\n");
    test::write_text(t / "list.yml", "- 1\n- 2\n");
    test::write_text(t / "binary.yml", png);
    test::write_text(t / "huge-matrix.yml", replaced(calib, "rows: 3", "rows: 200000000"));
    test::write_text(t / "nan-matrix.yml", "M1: [.nan, 0, 320, 0, 800, 240, 0, 0, 1]\n");
    test::write_text(t / "metres.yml",
                     replaced(calib, "data: [ -150., 5.0000000000000000e-01, 1. ]", "data: [ -0.15, 0.0005, 0.001 ]"));
    // ROS camera_info pairs: the checked-in one (tests/data/ros), spoilt one key at a time.
    const std::string ros_left = bytes_of(ros_example("left.yaml")), ros_right = bytes_of(ros_example("right.yaml"));
    test::write_text(t / "ros-fisheye.yaml", replaced(ros_left, "plumb_bob", "equidistant"));
    test::write_text(t / "ros-short.yaml", replaced(ros_left, "700.00000, 0.00000, 319.50000", "700.00000, 319.50000"));
    test::write_text(t / "ros-no-P.yaml", replaced(ros_right, "projection_matrix:", "projection:"));
    test::write_text(t / "ros-P-in-mm.yaml", replaced(ros_right, "-104.47153", "-104471.53"));
    test::write_text(t / "empty.yml", "");
    test::write_text(t / "bad.xml", "<?xml version=\"1.0\"?>\n<opencv_storage>\n<M1>3</M2>\n</opencv_storage>\n");
    test::write_text(t / "overlap.yml",
                     "spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0]}\n"
                     "  - {color: green, diameter_mm: 40, center_mm: [30, 0, 0]}\n");
    std::string many = "spheres:\n";
    for (int i = 0; i < 17; ++i) many += "  - {color: red, diameter_mm: 10, center_mm: [" + std::to_string(i * 20) + ", 0, 0]}\n";
    test::write_text(t / "many.yml", many);
    test::write_text(t / "nan-diameter.yml", "spheres:\n  - {color: red, diameter_mm: .nan, center_mm: [0, 0, 0]}\n"
                                             "  - {color: blue, diameter_mm: 40, center_mm: [90, 0, 0]}\n");
    test::write_text(t / "far.yml", "spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0]}\n"
                                    "  - {color: blue, diameter_mm: 40, center_mm: [1e300, 0, 0]}\n");
    test::write_text(t / "dup-key.yml", "ga: {population: 60}\nga: {population: 80}\n");
    test::write_text(t / "gens.yml", "ga: {generations_per_frame: 1000000000}\n");
    test::write_text(t / "bits.yml", "ga: {bits: 1000}\n");
    test::write_text(t / "nan-rate.yml", "ga: {mutation_rate: .nan}\n");
    test::write_text(t / "deep-config.yml", "ga: " + std::string(100000, '{'));
    test::write_text(t / "random.avi", std::string(4000, '\x5a') + png.substr(100, 2000));

    // Sequences: a gap on both sides, a gap on one side, undecodable frames, frames of another size.
    sequence("gap", {0, 1, 3, 4}, {0, 1, 3, 4}, png);
    sequence("one-side", {0, 1, 2}, {0, 2}, png);
    sequence("truncated", {0}, {0}, png.substr(0, 300));
    std::string flipped = png;
    for (std::size_t i = 200; i < flipped.size(); i += 97) flipped[i] = static_cast<char>(flipped[i] ^ 0x55);
    sequence("flipped", {0}, {0}, flipped);
    sequence("header-20000", {0}, {0}, png_claiming(20000, 20000, png));
    sequence("not-an-image", {0}, {0}, std::string(500, 'x'));
    sequence("dicom-at-128", {0}, {0}, bytes_of((test::tests_dir() / "data/repro/frame-timeout-dicom-at-128.png").string()));
    test::write_text(t / "half.png", png);
    cv::imwrite(t / "small.png", cv::Mat(240, 320, CV_8UC3, cv::Scalar(40, 80, 120)));
    sequence("small", {0, 1, 2}, {0, 1, 2}, bytes_of(t / "small.png"));

    // ledtrack's: one camera of the sequence's size and of another, LED markers and configs spoilt once each,
    // and a sequence whose second frame has another size.
    const std::string mono = "camera_matrix: {rows: 3, cols: 3, dt: d, data: [700, 0, 319.5, 0, 700, 239.5, 0, 0, 1]}\n"
                             "distortion_coefficients: [0, 0, 0, 0, 0]\n";
    test::write_text(t / "mono.yml", mono + "image_width: 640\nimage_height: 480\n");
    test::write_text(t / "mono-800.yml", mono + "image_width: 800\nimage_height: 600\n");
    const std::string leds = "leds:\n  - {name: A, color: green, diameter_mm: 10, position_mm: [-100, -50, 0]}\n"
                             "  - {name: B, color: blue, diameter_mm: 10, position_mm: [0, 0, 0]}\n"
                             "  - {name: C, color: red, diameter_mm: 10, position_mm: [100, 0, 0]}\n";
    test::write_text(t / "leds-amber.yml", replaced(leds, "color: red", "color: amber") + "pairs: [[A, B]]\n");
    test::write_text(t / "leds-pair.yml", leds + "pairs: [[A, Z]]\n");
    test::write_text(t / "led-method.yml", "led: {method: ransac}\n");
    test::write_text(t / "led-area.yml", "led: {min_area_px: 50, max_area_px: 40}\n");
    std::filesystem::create_directories(t.path() / "resized");
    test::write_text(t / "resized/0000.png", png);
    test::write_text(t / "resized/0001.png", bytes_of(t / "small.png"));
  }
  static void sequence(const std::string& name, const std::vector<int>& left, const std::vector<int>& right,
                       const std::string& bytes) {
    for (const auto& [side, frames] : {std::pair{"left", left}, std::pair{"right", right}}) {
      std::filesystem::create_directories(tmp_->path() / name / side);
      for (int f : frames) {
        char file[16];
        std::snprintf(file, sizeof file, "%04d.png", f);
        test::write_text((tmp_->path() / name / side / file).string(), bytes);
      }
    }
  }

  static std::string expand(const std::string& args) {
    std::string text = replaced(args, "{seq}", seq_->path().string());
    text = replaced(text, "{tmp}", tmp_->path().string());
    return replaced(text, "{repro}", (test::tests_dir() / "data" / "repro").string());
  }

  static ScratchDir* seq_;
  static ScratchDir* tmp_;
};
ScratchDir* BadInputs::seq_ = nullptr;
ScratchDir* BadInputs::tmp_ = nullptr;

// track with the rendered sequence, but for what a row changes.
std::string track(const std::string& extra, const std::string& calib = "{seq}/calib.yml",
                  const std::string& marker = "{seq}/marker.yml",
                  const std::string& sources = "--left '{seq}/left/%04d.png' --right '{seq}/right/%04d.png'",
                  const std::string& out = "{tmp}/poses.csv") {
  return "track --calib '" + calib + "' --marker '" + marker + "' " + sources + " --out '" + out + "' " + extra;
}
std::string with_out(const std::string& out) {
  return track("", "{seq}/calib.yml", "{seq}/marker.yml",
               "--left '{seq}/left/%04d.png' --right '{seq}/right/%04d.png'", out);
}
std::string with_config(const std::string& config) { return track("--config '" + config + "'"); }
std::string with_sources(const std::string& sources) { return track("", "{seq}/calib.yml", "{seq}/marker.yml", sources); }
std::string pair_of(const std::string& name) {
  return "--left '{tmp}/" + name + "/left/%04d.png' --right '{tmp}/" + name + "/right/%04d.png'";
}

// ledtrack on the sequence's left camera, but for what a row changes.
std::string ledtrack(const std::string& extra, const std::string& calib = "{tmp}/mono.yml",
                     const std::string& source = "{seq}/left/%04d.png", const std::string& out = "{tmp}/leds.csv") {
  return "ledtrack --calib '" + calib + "' --source '" + source + "' --out '" + out + "' " + extra;
}

std::string ros_example(const std::string& file) { return (test::tests_dir() / "data" / "ros" / file).string(); }

std::vector<Row> rows() {
  std::vector<Row> r;
  // Calibrations: every reproducer found from outside, then what a parser must survive.
  for (const char* file :
       {"calib-crash-0892c503096ba8c18a10e1f3e2c9bfb17908c1df", "calib-crash-132a267de0e5bae6de398bbbb24ce35886e6fca2",
        "calib-crash-1e9744030fcefbaf7252e4b777737b5ed2a15862", "calib-crash-4762599f3c10ce1e27319b5ad312bad675c9ca75",
        "calib-crash-668c89238bac0b73eb998615b8f2bccf234f73af", "calib-crash-6f180c129d744dcb68f30b29d12209a73a54f553",
        "calib-crash-70b47bc2a5ba9b04a239f5f70dc0e00a54102516", "calib-crash-8596f915f9643d144bf5c77f7aff9e7ae73a24ff",
        "calib-crash-8af09f97a1bb4c07ca380976afa256ea9ca8d14d", "calib-crash-8c563ee66c2384d818d7234df29f4bb4002a6d87",
        "calib-crash-9d96cc13d01df285541d5929c83b489c72b9ac56", "calib-crash-b99d1c4f4391f0abea8b3d75559af16556b8e925",
        "calib-crash-bc422e7e14905a11aa84b349fe9e4e67f6186fe5", "calib-crash-ddc8f782a468be8d8362830c419a7b4571da8eb0",
        "calib-crash-fe909e916d3e53386f0e663a190913678d002c3a", "calib-xml-nul.xml", "calib-xml-segv.xml",
        "calib-seq-root.yml", "calib-length_error.yml"})
    r.push_back({file, track("", std::string("{repro}/") + file), 2, file});
  r.push_back({"calib nested 100000 [", track("", "{tmp}/deep.yml"), 2, "deep.yml: cannot open/parse: nested deeper"});
  r.push_back({"calib nested 100000 {", track("", "{tmp}/deep.json"), 2, "deep.json: cannot open/parse: nested deeper"});
  r.push_back({"calib nested 100000 <a>", track("", "{tmp}/deep.xml"), 2, "deep.xml: cannot open/parse: nested deeper"});
  r.push_back({"calib over 1 MiB", track("", "{tmp}/big.yml"), 2, "big.yml: cannot open/parse: 2097155 bytes"});
  r.push_back({"calib top-level list", track("", "{tmp}/list.yml"), 2, "list.yml: cannot open/parse: the top level"});
  r.push_back({"calib binary", track("", "{tmp}/binary.yml"), 2, "binary.yml: cannot open/parse: control character"});
  r.push_back({"calib 200000000 rows", track("", "{tmp}/huge-matrix.yml"), 2, "huge-matrix.yml: key M1: not a matrix"});
  r.push_back({"calib nan", track("", "{tmp}/nan-matrix.yml"), 2, "nan-matrix.yml: key M1: non-finite value"});
  r.push_back({"calib empty", track("", "{tmp}/empty.yml"), 2, "empty.yml: key M1 (or K1) missing"});
  r.push_back({"calib bad xml", track("", "{tmp}/bad.xml"), 2, "bad.xml: cannot open/parse: line 3"});
  r.push_back({"calib missing", track("", "{tmp}/nope.yml"), 2, "nope.yml: cannot open/parse: no such file"});
  r.push_back({"calib is a folder", track("", "{tmp}"), 2, "cannot open/parse: no such file or not readable"});
  r.push_back({"calib second missing", track("", "{seq}/calib.yml,{tmp}/nope.yml"), 2, "nope.yml: cannot open/parse"});
  r.push_back({"calib T in metres", track("", "{tmp}/metres.yml"), 2,
               "metres.yml: key T: baseline 0.150004 mm is under 1 mm: the calibration looks like metres"});
  r.push_back({"calib ROS pair swapped", track("", ros_example("right.yaml") + "," + ros_example("left.yaml")), 2,
               "right.yaml: projection_matrix: the first camera's P has an offset"});
  r.push_back({"calib ROS unknown model", track("", "{tmp}/ros-fisheye.yaml," + ros_example("right.yaml")), 2,
               "ros-fisheye.yaml: distortion_model: unsupported distortion model 'equidistant'"});
  r.push_back({"calib ROS data length", track("", "{tmp}/ros-short.yaml," + ros_example("right.yaml")), 2,
               "ros-short.yaml: camera_matrix.data: has 8 values, rows x cols = 3x3 needs 9"});
  r.push_back({"calib ROS missing key", track("", ros_example("left.yaml") + ",{tmp}/ros-no-P.yaml"), 2,
               "ros-no-P.yaml: projection_matrix: missing"});
  r.push_back({"calib ROS P in mm", track("", ros_example("left.yaml") + ",{tmp}/ros-P-in-mm.yaml"), 2,
               "ros-P-in-mm.yaml: projection_matrix: baseline 150004 mm is over 5000 mm"});
  r.push_back({"calib one ROS file", track("", ros_example("left.yaml")), 2,
               "a ROS camera_info file describes one camera"});
  r.push_back({"calib wrong image size", track("", "{seq}/calib.yml", "{seq}/marker.yml", "--sbs '{tmp}/half.png'"),
               2, "do not match the frames"});

  // Markers.
  r.push_back({"marker coincident", track("", "{seq}/calib.yml", "{repro}/marker-coincident.yml"), 2,
               "spheres[0] and spheres[1] overlap: centres 0 mm apart"});
  r.push_back({"marker overlapping", track("", "{seq}/calib.yml", "{tmp}/overlap.yml"), 2,
               "overlap.yml: spheres[0] and spheres[1] overlap: centres 30 mm apart"});
  r.push_back({"marker 17 spheres", track("", "{seq}/calib.yml", "{tmp}/many.yml"), 2, "spheres: expected at most 16"});
  r.push_back({"marker nan diameter", track("", "{seq}/calib.yml", "{tmp}/nan-diameter.yml"), 2,
               "spheres[0].diameter_mm: non-finite value"});
  r.push_back({"marker far centre", track("", "{seq}/calib.yml", "{tmp}/far.yml"), 2, "spheres[1].center_mm must lie"});
  r.push_back({"marker nested", track("", "{seq}/calib.yml", "{tmp}/deep.yml"), 2, "deep.yml: cannot open/parse"});
  r.push_back({"marker binary", track("", "{seq}/calib.yml", "{tmp}/binary.yml"), 2, "binary.yml: cannot open/parse"});
  r.push_back({"marker is a calibration", track("", "{seq}/calib.yml", "{seq}/calib.yml"), 2, "calib.yml: M1: unknown key"});

  // Tracker configs.
  for (const char* file : {"config-cpu_threads-100000.yml", "config-islands-1e9.yml", "config-leader-1e9.yml",
                           "config-population-1e9.yml"})
    r.push_back({file, with_config(std::string("{repro}/") + file), 2, file});
  r.push_back({"config duplicate key", with_config("{tmp}/dup-key.yml"), 2, "dup-key.yml"});
  r.push_back({"config 1e9 generations", with_config("{tmp}/gens.yml"), 2, "ga.generations_per_frame: must be in"});
  r.push_back({"config 1000 bits", with_config("{tmp}/bits.yml"), 2, "ga.bits"});
  r.push_back({"config nan rate", with_config("{tmp}/nan-rate.yml"), 2, "ga.mutation_rate: non-finite value"});
  r.push_back({"config nested", with_config("{tmp}/deep-config.yml"), 2, "deep-config.yml: cannot open/parse: nested"});
  r.push_back({"config binary", with_config("{tmp}/binary.yml"), 2, "binary.yml: cannot open/parse"});

  // Sources.
  r.push_back({"frame 2 missing on both sides", with_sources(pair_of("gap")), 3,
               "frame 2 missing, but " });
  r.push_back({"frame 1 missing on the right", with_sources(pair_of("one-side")), 3, "right/%04d.png: frame 1 missing"});
  r.push_back({"truncated PNG", with_sources(pair_of("truncated")), 3, "frame 0 cannot be decoded"});
  r.push_back({"bit-flipped PNG", with_sources(pair_of("flipped")), 3, "frame 0 cannot be decoded"});
  r.push_back({"PNG header of 20000x20000", with_sources(pair_of("header-20000")), 3, "frame 0 cannot be decoded"});
  r.push_back({"not an image", with_sources(pair_of("not-an-image")), 3, "is not a PNG, JPEG, BMP, TIFF or PNM"});
  r.push_back({"fuzzed PNG that OpenCV took for DICOM", with_sources(pair_of("dicom-at-128")), 3,
               "is not a PNG, JPEG, BMP, TIFF or PNM"});
  r.push_back({"random bytes as video", with_sources("--left '{tmp}/random.avi' --right '{tmp}/random.avi'"), 3,
               "random.avi: cannot open"});
  r.push_back({"bad GStreamer pipeline", with_sources("--left 'videotestsrc ! no_such_element ! appsink' --right x"), 3,
               "no_such_element ! appsink: cannot open: no element \"no_such_element\""});
  r.push_back({"GStreamer syntax error", with_sources("--left 'videotestsrc ! ! appsink' --right x"), 3,
               "videotestsrc ! ! appsink: cannot open: syntax error"});
  r.push_back({"camera that is not there", with_sources("--left 97 --right 98"), 3, "97: cannot open"});
  r.push_back({"missing video file", with_sources("--left '{tmp}/none.avi' --right '{tmp}/none.avi'"), 3, "none.avi: cannot open"});
  r.push_back({"pattern of two fields", with_sources("--left '{seq}/%d/%04d.png' --right x"), 3, "one integer field"});
  r.push_back({"pattern of 5000-digit width", with_sources("--left '{seq}/%0" + std::string(5000, '9') + "d.png' --right x"),
               3, "one integer field"});
  r.push_back({"pattern of width 999", with_sources("--left '{seq}/left/%0999d.png' --right x"), 3, "width up to 99"});
  r.push_back({"pattern matching nothing", with_sources("--left '{tmp}/%04d.png' --right '{tmp}/%04d.png'"), 3,
               "neither"});
  r.push_back({"sides of different sizes",
               with_sources("--left '{seq}/left/%04d.png' --right '{tmp}/small/right/%04d.png'"), 3, "differ"});
  r.push_back({"no source", track("", "{seq}/calib.yml", "{seq}/marker.yml", ""), 2, "need --left and --right"});

  // Arguments.
  r.push_back({"--frames -5", track("--frames -5"), 2, "--frames"});
  r.push_back({"--frames 0", track("--frames 0"), 2, "--frames"});
  r.push_back({"--frames text", track("--frames many"), 2, "--frames"});
  r.push_back({"--fps nan", track("--fps nan"), 2, "--fps: must be a finite number"});
  r.push_back({"--fps inf", track("--fps inf"), 2, "--fps: must be a finite number"});
  r.push_back({"--fps -30", track("--fps -30"), 2, "--fps"});
  r.push_back({"--backend warp", track("--backend warp"), 2, "warp"});
  r.push_back({"--out with unknown extension", with_out("{tmp}/poses.txt"), 2, "poses.txt"});
  r.push_back({"--out in a missing folder", with_out("{tmp}/no/such/folder/poses.csv"), 3, "poses.csv"});
  r.push_back({"dock --duration nan", "dock --duration nan --out '{tmp}/dock'", 2, "--duration: must be a finite"});
  r.push_back({"dock --duration 1e9", "dock --duration 1e9 --out '{tmp}/dock'", 2, "--duration: must be a finite"});
  r.push_back({"dock --runs 0", "dock --runs 0 --out '{tmp}/dock'", 2, "--runs"});
  r.push_back({"dock unknown scenario", "dock --scenario atlantis --out '{tmp}/dock'", 2, "atlantis"});
  r.push_back({"dock config nested", "dock --config '{tmp}/deep-config.yml' --out '{tmp}/dock'", 2, "nested"});
  r.push_back({"dock plug-in law without a plug-in", "dock --law plugin --out '{tmp}/dock'", 2, "control.plugin.path"});
  r.push_back({"render --frames 0", "render --frames 0 --out '{tmp}/render'", 2, "--frames"});
  r.push_back({"bench --min-time nan", "bench --min-time nan", 2, "--min-time: must be a finite"});
  r.push_back({"bench --threads 0", "bench --threads 0", 2, "--threads"});
  r.push_back({"bench --populations 0", "bench --populations 0", 2, "--populations"});
  r.push_back({"gasweep --seeds 100000", "gasweep --seeds 100000 --out '{tmp}/sweep'", 2, "--seeds 100000"});
  r.push_back({"compare missing truth", "compare --truth '{tmp}/none.csv' --poses '{tmp}/none.csv'", 3, "none.csv"});
  r.push_back({"compare binary truth", "compare --truth '{tmp}/binary.yml' --poses '{tmp}/binary.yml'", 3, "binary.yml"});
  r.push_back({"ledtrack stereo calibration", ledtrack("", "{seq}/calib.yml"), 2,
               "calib.yml: key camera_matrix missing"});
  r.push_back({"ledtrack ROS camera of another size",
               ledtrack("", ros_example("left.yaml"), "{tmp}/small/left/%04d.png"), 2, "left.yaml: image_width/image_height 640x480 do not match the frames 320x240"});
  r.push_back({"ledtrack calibration of another size", ledtrack("", "{tmp}/mono-800.yml"), 2,
               "mono-800.yml: image_width/image_height 800x600 do not match the frames 640x480"});
  r.push_back({"ledtrack marker colour", ledtrack("--marker '{tmp}/leds-amber.yml'"), 2,
               "leds-amber.yml: leds[2].color: unknown colour 'amber'"});
  r.push_back({"ledtrack marker pair", ledtrack("--marker '{tmp}/leds-pair.yml'"), 2,
               "leds-pair.yml: pairs[0][1]: no light named 'Z'"});
  r.push_back({"ledtrack sphere marker", ledtrack("--marker '{seq}/marker.yml'"), 2,
               "marker.yml: spheres: unknown key"});
  r.push_back({"ledtrack config method", ledtrack("--config '{tmp}/led-method.yml'"), 2,
               "led-method.yml: led.method: must be paper or pnp, got 'ransac'"});
  r.push_back({"ledtrack config area", ledtrack("--config '{tmp}/led-area.yml'"), 2, "led.min_area_px: must be <"});
  r.push_back({"ledtrack source missing", ledtrack("", "{tmp}/mono.yml", "{tmp}/none.avi"), 3,
               "none.avi: cannot open"});
  r.push_back({"ledtrack frame undecodable", ledtrack("", "{tmp}/mono.yml", "{tmp}/truncated/left/%04d.png"), 3,
               "frame 0 cannot be decoded"});
  r.push_back({"ledtrack frame of another size", ledtrack("", "{tmp}/mono.yml", "{tmp}/resized/%04d.png"), 3,
               "resized/%04d.png: frame 1 is 320x240, the first frame 640x480"});
  r.push_back({"ledtrack --out txt", ledtrack("", "{tmp}/mono.yml", "{seq}/left/%04d.png", "{tmp}/leds.txt"), 2,
               "leds.txt"});
  r.push_back({"ledtrack --fps nan", ledtrack("--fps nan"), 2, "--fps: must be a finite number"});
  r.push_back({"ledtrack --frames 0", ledtrack("--frames 0"), 2, "--frames"});
  r.push_back({"ledtrack no source", "ledtrack --calib '{tmp}/mono.yml' --out '{tmp}/leds.csv'", 2, "--source"});
  r.push_back({"unknown subcommand", "teleport --far", 2, "unknown subcommand 'teleport'"});
  r.push_back({"no subcommand", "", 2, "subcommand"});
  return r;
}

// Progress lines ("track: 2/3 frames, ...") are the only other lines a failing run may print.
bool is_progress(const std::string& line) {
  static const std::regex progress(R"(^[a-z][a-z0-9 _-]*: \d+(/\d+)? (frames|runs), .*)");
  return std::regex_match(line, progress);
}

TEST_F(BadInputs, EachRowExitsWithItsCodeAndOneLine) {
  constexpr int kLimitS = 60;  // generous under the sanitizers; the slowest row takes a second in release
  for (const Row& row : rows()) {
    SCOPED_TRACE(row.name);
    const test::CommandResult r = test::run_dualeye(expand(row.args), kLimitS);
    EXPECT_NE(r.exit_code, 124) << "hung: killed after " << kLimitS << " s";
    EXPECT_LT(r.exit_code, 128) << "ended by signal " << r.exit_code - 128;
    EXPECT_EQ(r.exit_code, row.code) << r.err;
    std::vector<std::string> lines;
    std::istringstream err(r.err);
    for (std::string line; std::getline(err, line);)
      if (!line.empty() && !is_progress(line)) lines.push_back(line);
    ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
    EXPECT_EQ(lines[0].rfind("dualeye: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(expand(row.named)), std::string::npos) << "the line must name '" << row.named
                                                                   << "': " << lines[0];
  }
}

// GStreamer scans its plug-ins into a registry on first use. With a fresh registry, a pipeline that names an
// unknown element once got as far as starting its source, whose thread printed a GLib critical after the error
// line (CI saw it; about half of the runs here). Each run gets a registry of its own, through the environment
// the binary inherits.
TEST_F(BadInputs, BadPipelineOnAFreshGStreamerRegistryPrintsOneLine) {
  for (int run = 0; run < 6; ++run) {
    SCOPED_TRACE("run " + std::to_string(run));
    const std::string registry = (tmp_->path() / ("registry-" + std::to_string(run) + ".bin")).string();
    ::setenv("GST_REGISTRY", registry.c_str(), 1);
    const test::CommandResult r =
        test::run_dualeye(expand(with_sources("--left 'videotestsrc ! no_such_element ! appsink' --right x")), 60);
    ::unsetenv("GST_REGISTRY");
    EXPECT_TRUE(std::filesystem::exists(registry)) << "the run did not use the fresh registry";
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace dualeye
