#pragma once
// Internal: the scenes the benchmark renders.
#include <string>
#include <vector>

#include "bench/parts.h"
#include "scene/scene.h"

namespace p3ds::bench {

// The figures' base material (docs/MODEL.md §9): Phong, diffuse = ambient (0.10, 0.55, 0.10), specular 0.9
// grey, level 100 %, glossiness 30, soften 0.1.
Material figureBaseMaterial();

// The sample slot (scene/default_view.h swatchScene) with the base material, size² pixels.
Scene benchSwatch(int size);

// A figure scene by its path under samples/figures ("fig5/level_200.json"), its longer side
// resized to `size`. Figure 4's checker.png is written into c.tmp once. False (error in
// c.diag) when the scene cannot be loaded or the figures module is not built.
bool loadFigureScene(Context& c, const std::string& rel, int size, Scene& out);

// The figure scenes the render part measures (one per strip figure; see PERFORMANCE.md).
const std::vector<std::string>& benchFigureScenes();

}  // namespace p3ds::bench
