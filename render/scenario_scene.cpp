#include "render/scenario_scene.h"

#include "core/errors.h"
#include "core/io/yaml_map.h"
#include "core/vision/target_yaml.h"

namespace camstick::render {

vision::TargetModel scenario_target(const sim::Scenario& scenario) {
  return vision::read_target_section(scenario.target, scenario.source);
}

RenderScene make_render_scene(const sim::Scenario& scenario) {
  RenderScene scene;
  scene.target = scenario_target(scenario);
  scene.T_W_B = scenario.T_W_B;
  scene.options = read_render_options(scenario.render, scenario.source);
  return scene;
}

}  // namespace camstick::render
