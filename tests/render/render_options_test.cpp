// The render: section is read strictly: defaults when absent, presets, and one-line
// errors naming the file, line and key for bad values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "render/render_options.h"

namespace camstick {
namespace {

YAML::Node parse(const std::string& text) { return YAML::Load(text); }

std::string error_of(const std::string& text) {
  try {
    render::read_render_options(parse(text), "scenario.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RenderOptions, AbsentSectionGivesInAirSunLitDefaults) {
  const render::RenderOptions o = render::read_render_options(YAML::Node(), "scenario.yaml");
  EXPECT_TRUE(o.water.in_air());
  EXPECT_TRUE(o.sun.enabled);
  EXPECT_TRUE(o.lights.empty());
  EXPECT_EQ(o.sensor.encoding, "linear");
  EXPECT_DOUBLE_EQ(o.tank.size_m.x(), 2.2);
  EXPECT_DOUBLE_EQ(o.tank.water_level_m, 0.8);
}

TEST(RenderOptions, PresetsAreOverriddenKeyByKey) {
  const render::RenderOptions o =
      render::read_render_options(parse("water: {preset: dyed_scattering, scattering_per_m: [0.1, 0.2, 0.3]}\n"
                                        "lights:\n  - {T_C_L: {t: [0.1, 0, 0], rpy_deg: [0, 0, 0]}}\n"),
                                  "scenario.yaml");
  EXPECT_EQ(o.water.preset, "dyed_scattering");
  EXPECT_DOUBLE_EQ(o.water.scattering_per_m.y(), 0.2);
  EXPECT_DOUBLE_EQ(o.water.attenuation_per_m.x(), render::water_preset("dyed_scattering", "x").attenuation_per_m.x());
  ASSERT_EQ(o.lights.size(), 1u);
  EXPECT_FALSE(o.sun.enabled) << "lights without a sun: section light the scene alone";
}

TEST(RenderOptions, RejectsUnknownKeysPresetsAndImpossibleWater) {
  EXPECT_THAT(error_of("supersampling: 3\nwater: {preset: clear}\nfog: 1\n"),
              testing::HasSubstr("scenario.yaml:3: unknown key 'render.fog'"));
  EXPECT_THAT(error_of("water: {preset: muddy}\n"),
              testing::AllOf(testing::HasSubstr("key 'render.water.preset'"), testing::HasSubstr("'muddy'"),
                             testing::HasSubstr("expected one of air, clear, dyed_scattering")));
  EXPECT_THAT(error_of("water: {preset: clear, scattering_per_m: [1, 1, 1]}\n"),
              testing::HasSubstr("at most the attenuation"));
  EXPECT_THAT(error_of("supersampling: 9\n"), testing::HasSubstr("key 'render.supersampling'"));
  EXPECT_THAT(error_of("sensor: {encoding: gamma}\n"), testing::HasSubstr("key 'render.sensor.encoding'"));
  std::string five_lights = "lights:\n";
  for (int i = 0; i < 5; ++i) five_lights += "  - {T_C_L: {t: [0, 0, 0], rpy_deg: [0, 0, 0]}}\n";
  EXPECT_THAT(error_of(five_lights), testing::HasSubstr("at most 4"));
}

}  // namespace
}  // namespace camstick
