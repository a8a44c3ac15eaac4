#pragma once
// The paper's three-marker target as the scenarios describe it (10 cm DICT_4X4_50
// markers centred on 15 cm plates on the three faces of the corner), for vision tests.
#include "core/io/yaml_map.h"
#include "core/vision/target_yaml.h"

namespace camstick::testing {

inline vision::TargetModel paper_target() {
  return vision::read_target(io::YamlMap::parse(
      "dictionary: DICT_4X4_50\nmarker_size_m: 0.10\nplate_size_m: 0.15\nmarkers:\n"
      "  - {id: 0, face: xy, center_m: [0.075, 0.075]}\n  - {id: 1, face: yz, center_m: [0.075, 0.075]}\n"
      "  - {id: 2, face: zx, center_m: [0.075, 0.075]}\n",
      "target"));
}

}  // namespace camstick::testing
