// The target: section is read strictly and validated; the refined-target file reads back
// to the same model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/io/yaml_map.h"
#include "core/vision/target_yaml.h"

namespace camstick {
namespace {

const char* kTarget =
    "dictionary: DICT_4X4_50\nmarker_size_m: 0.10\nplate_size_m: 0.15\nmarkers:\n"
    "  - {id: 0, face: xy, center_m: [0.075, 0.075]}\n  - {id: 1, face: yz, center_m: [0.075, 0.075]}\n"
    "  - {id: 2, face: zx, center_m: [0.075, 0.075]}\n";

std::string error_of(const std::string& text) {
  try {
    vision::read_target(io::YamlMap::parse(text, "target.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TargetYaml, FacesPlaceMarkersOnBsCoordinatePlanesFacingTheOctant) {
  const vision::TargetModel t = vision::read_target(io::YamlMap::parse(kTarget, "target.yaml"));
  ASSERT_EQ(t.markers.size(), 3u);
  // Marker normals (z_M) are B's axes, pointing into the open octant; centres on the faces.
  EXPECT_TRUE(t.find(0)->T_B_M.linear().col(2).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(t.find(1)->T_B_M.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(t.find(2)->T_B_M.linear().col(2).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(t.find(1)->T_B_M.translation().isApprox(Eigen::Vector3d(0.0, 0.075, 0.075)));
  for (const auto& m : t.markers) EXPECT_NEAR(m.T_B_M.linear().determinant(), 1.0, 1e-12);
  // Corners in OpenCV's order: top-left, top-right, bottom-right, bottom-left of the print.
  const auto c = t.corners_B(*t.find(0));
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector3d(0.025, 0.125, 0.0)));
  EXPECT_TRUE(c[2].isApprox(Eigen::Vector3d(0.125, 0.025, 0.0)));
}

TEST(TargetYaml, FormattedModelReadsBackToTheSamePoses) {
  const vision::TargetModel t = vision::read_target(io::YamlMap::parse(kTarget, "target.yaml"));
  const vision::TargetModel back =
      vision::read_target(io::YamlMap::parse(vision::format_target_yaml(t, "refined\ntwo lines"), "back.yaml"));
  ASSERT_EQ(back.markers.size(), t.markers.size());
  for (size_t i = 0; i < t.markers.size(); ++i) {
    EXPECT_EQ(back.markers[i].id, t.markers[i].id);
    EXPECT_EQ(back.markers[i].face, t.markers[i].face);
    EXPECT_TRUE(back.markers[i].T_B_M.isApprox(t.markers[i].T_B_M, 1e-12));
  }
}

TEST(TargetYaml, BadTargetsAreOneLineErrorsNamingTheKey) {
  std::string text = kTarget;
  EXPECT_THAT(error_of(std::string(text).replace(text.find("DICT_4X4_50"), 11, "DICT_9X9_7")),
              testing::AllOf(testing::HasSubstr("target.yaml:1: key 'dictionary'"),
                             testing::HasSubstr("unknown ArUco dictionary 'DICT_9X9_7'"),
                             testing::HasSubstr("DICT_APRILTAG_36h11")));
  EXPECT_THAT(error_of(std::string(text).replace(text.find("id: 2"), 5, "id: 1")),
              testing::HasSubstr("marker id 1 appears twice"));
  EXPECT_THAT(error_of(std::string(text).replace(text.find("id: 2"), 5, "id: 77")),
              testing::HasSubstr("marker id 77 is not in DICT_4X4_50 (expected 0..49)"));
  EXPECT_THAT(error_of(std::string(text).replace(text.find("[0.075, 0.075]"), 14, "[0.12, 0.075]")),
              testing::HasSubstr("does not fit on its xy plate"));
  EXPECT_THAT(error_of(std::string(text).replace(text.find("face: yz"), 8, "face: xz")),
              testing::HasSubstr("key 'markers[1].face' is 'xz'"));
  EXPECT_THAT(error_of(std::string(text) + "colour: red\n"), testing::HasSubstr("unknown key 'colour'"));
}

}  // namespace
}  // namespace camstick
