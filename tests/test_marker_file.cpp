// Marker files (host/files/marker_file): every bad input is a UsageError that names the file and the key path; a
// saved marker reads back exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "host/files/marker_file.hpp"
#include "support/expect_error.hpp"
#include "support/loader_fixture.hpp"

namespace dualeye {
namespace {

const char* const kContractMarker = R"(name: rgb-three-sphere
spheres:
  - color: red
    diameter_mm: 40
    center_mm: [-60, 0, 0]
  - color: green
    diameter_mm: 40
    center_mm: [0, -60, -20]
  - color: blue
    diameter_mm: 40
    center_mm: [60, 0, 0]
colors:
  red:   {hue_deg: [340, 20], sat_min: 0.35, val_min: 0.15}
)";

// The contract example with more lines after it (appended rather than `std::string + literal`, on which GCC 12 at
// -O3 warns of a memcpy out of bounds that cannot happen).
std::string contract_marker_and(const char* more) {
  std::string text = kContractMarker;
  text.append(more);
  return text;
}

class MarkerFile : public test::LoaderTest<&load_marker> {
 protected:
  MarkerFile() : LoaderTest("io-marker", "marker.yml") {}
};

TEST_F(MarkerFile, ReadsTheContractExample) {
  const Marker marker = load_marker(write(kContractMarker));
  EXPECT_EQ(marker.name, "rgb-three-sphere");
  ASSERT_EQ(marker.spheres.size(), 3u);
  EXPECT_EQ(marker.spheres[1].color, "green");
  EXPECT_EQ(marker.spheres[1].diameter_mm, 40);
  EXPECT_EQ(marker.spheres[1].center_marker_mm, Eigen::Vector3d(0, -60, -20));
  for (const Sphere& s : marker.spheres) {
    ASSERT_GE(s.class_index, 0);
    EXPECT_EQ(marker.classes.at(s.class_index).name, s.color);
  }
  const HueClass& red = marker.classes.at(marker.spheres[0].class_index);
  EXPECT_EQ(red.hue_lo_deg, 340) << "a wrapping range keeps lo > hi";
  EXPECT_EQ(red.hue_hi_deg, 20);
  EXPECT_EQ(red.sat_min, 0.35);
}

TEST_F(MarkerFile, SpheresAloneUseTheBuiltInClasses) {
  const Marker marker =
      load_marker(write("spheres:\n"
                        "  - {color: blue, diameter_mm: 30, center_mm: [0, 0, 0]}\n"
                        "  - {color: red, diameter_mm: 30, center_mm: [50, 0, 0]}\n"));
  const std::vector<HueClass> builtins = builtin_hue_classes();
  ASSERT_EQ(marker.classes.size(), builtins.size());
  EXPECT_EQ(marker.classes[marker.spheres[0].class_index].hue_lo_deg,
            builtins[marker.spheres[0].class_index].hue_lo_deg);
  EXPECT_EQ(marker.classes[marker.spheres[0].class_index].name, "blue");
}

TEST_F(MarkerFile, ColorsOverrideABuiltInAndAddNewClasses) {
  const Marker marker =
      load_marker(write("spheres:\n"
                        "  - {color: orange, diameter_mm: 30, center_mm: [0, 0, 0]}\n"
                        "  - {color: green, diameter_mm: 30, center_mm: [50, 0, 0]}\n"
                        "colors:\n"
                        "  green: {hue_deg: [90, 150], sat_min: 0.5, val_min: 0.2}\n"
                        "  orange: {hue_deg: [20, 45], sat_min: 0.4, val_min: 0.3}\n"));
  ASSERT_EQ(marker.classes.size(), builtin_hue_classes().size() + 1);
  const HueClass& orange = marker.classes.at(marker.spheres[0].class_index);
  EXPECT_EQ(orange.name, "orange");
  EXPECT_EQ(orange.hue_hi_deg, 45);
  const HueClass& green = marker.classes.at(marker.spheres[1].class_index);
  EXPECT_EQ(green.hue_lo_deg, 90);
  EXPECT_EQ(green.sat_min, 0.5);
  EXPECT_EQ(std::count_if(marker.classes.begin(), marker.classes.end(), [](auto& c) { return c.name == "green"; }), 1);
}

TEST_F(MarkerFile, MissingKeyIsNamedWithItsPath) {
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0]}\n"
                  "  - {color: blue, center_mm: [60, 0, 0]}\n"),
            "spheres[1].diameter_mm: missing");
  EXPECT_EQ(error("name: empty\n"), "spheres: missing");
}

TEST_F(MarkerFile, NonPositiveDiameterIsRejected) {
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0]}\n"
                  "  - {color: blue, diameter_mm: -4, center_mm: [60, 0, 0]}\n"),
            "spheres[1].diameter_mm: must be > 0, got -4");
}

TEST_F(MarkerFile, UnknownColourIsNamed) {
  const std::string message = error(
      "spheres:\n  - {color: purple, diameter_mm: 40, center_mm: [0, 0, 0]}\n"
      "  - {color: blue, diameter_mm: 40, center_mm: [60, 0, 0]}\n");
  EXPECT_CONTAINS(message, "spheres[0].color: unknown colour 'purple'");
}

TEST_F(MarkerFile, UnknownKeysAreErrors) {
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0], radius_mm: 20}\n"
                  "  - {color: blue, diameter_mm: 40, center_mm: [60, 0, 0]}\n"),
            "spheres[0].radius_mm: unknown key");
  EXPECT_EQ(error(contract_marker_and("colour: red\n")), "colour: unknown key");
  EXPECT_EQ(error(contract_marker_and("  blue: {hue_deg: [190, 260], sat_min: 0.3, value_min: 0.1}\n")),
            "colors.blue.value_min: unknown key");
}

TEST_F(MarkerFile, BadValuesAreNamed) {
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0]}\n"
                  "  - {color: blue, diameter_mm: 40, center_mm: [60, 0, 0]}\n"),
            "spheres[0].center_mm: expected a list of 3 numbers");
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: big, center_mm: [0, 0, 0]}\n"
                  "  - {color: blue, diameter_mm: 40, center_mm: [60, 0, 0]}\n"),
            "spheres[0].diameter_mm: expected a number, got 'big'");
  EXPECT_EQ(error("spheres:\n  - {color: red, diameter_mm: 40, center_mm: [0, 0, 0]}\n"),
            "spheres: expected two or more spheres, got 1");
  EXPECT_EQ(error(contract_marker_and("  blue: {hue_deg: [190, 400], sat_min: 0.3, val_min: 0.1}\n")),
            "colors.blue.hue_deg[1]: must be in [0, 360], got 400");
  EXPECT_EQ(error(contract_marker_and("  blue: {hue_deg: [190, 260], sat_min: 1.5, val_min: 0.1}\n")),
            "colors.blue.sat_min: must be in [0, 1], got 1.5");
}

TEST_F(MarkerFile, SyntaxErrorNamesTheFile) { EXPECT_CONTAINS(error("spheres: [unclosed\n"), "cannot open/parse"); }

TEST_F(MarkerFile, SaveThenLoadIsExact) {
  Marker marker;
  marker.name = "four spheres";
  marker.classes = builtin_hue_classes();
  marker.classes[0].hue_lo_deg = 345.5;
  marker.classes.push_back({"yellow", 45, 70, 0.3, 0.2});
  marker.spheres = {{"red", 0, 40.25, {-60.1, 0, 0.3}},
                    {"yellow", 3, 35, {0, -60, -20}},
                    {"blue", 2, 0.1 + 0.2, {60, 1e-3, 1.0 / 3.0}}};
  const std::string path = dir_ / "saved.yml";
  save_marker(marker, path);
  const Marker back = load_marker(path);
  EXPECT_EQ(back.name, marker.name);
  ASSERT_EQ(back.spheres.size(), marker.spheres.size());
  for (std::size_t i = 0; i < marker.spheres.size(); ++i) {
    EXPECT_EQ(back.spheres[i].color, marker.spheres[i].color);
    EXPECT_EQ(back.spheres[i].class_index, marker.spheres[i].class_index);
    EXPECT_EQ(back.spheres[i].diameter_mm, marker.spheres[i].diameter_mm);
    EXPECT_EQ(back.spheres[i].center_marker_mm, marker.spheres[i].center_marker_mm);
  }
  ASSERT_EQ(back.classes.size(), marker.classes.size());
  for (std::size_t i = 0; i < marker.classes.size(); ++i) {
    EXPECT_EQ(back.classes[i].name, marker.classes[i].name);
    EXPECT_EQ(back.classes[i].hue_lo_deg, marker.classes[i].hue_lo_deg);
    EXPECT_EQ(back.classes[i].hue_hi_deg, marker.classes[i].hue_hi_deg);
    EXPECT_EQ(back.classes[i].sat_min, marker.classes[i].sat_min);
    EXPECT_EQ(back.classes[i].val_min, marker.classes[i].val_min);
  }
}

}  // namespace
}  // namespace dualeye
