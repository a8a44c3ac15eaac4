#pragma once
/// The render scene of a scenario: its `target:` section (core/vision/target_yaml.h) at
/// its T_W_B, and its `render:` section (render_options.h).
#include "render/fisheye_renderer.h"
#include "sim/scenario.h"

namespace camstick::render {

/// Throws InputError naming the scenario file when it has no `target:` section or a
/// section is malformed.
RenderScene make_render_scene(const sim::Scenario& scenario);

/// The target model of the scenario's `target:` section (InputError when absent).
vision::TargetModel scenario_target(const sim::Scenario& scenario);

}  // namespace camstick::render
