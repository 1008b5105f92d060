#pragma once
// The defaults a case of each scene starts from (docs/config.md): couette's are CaseConfig{}
// (the paper's Fig. 3 case); poiseuille keeps the paper's channel and fluid with resting walls
// and a body force; taylor_green and cavity start from the field's unit-box benchmark at
// Re = 100 (scene_defaults.cpp). The case loader starts a case from the defaults of the scene
// it names (scene.type in the file or a --set override), then applies the file and overrides.
#include "sph/simulation/case_config.hpp"

namespace sph {

CaseConfig scene_defaults(SceneType type);

}  // namespace sph
