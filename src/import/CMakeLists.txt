# import: raw .3ds → canonical material (material.h: the colour-chunk precedence, mapMaterial).
# Standard library and GLM only, over the reader's raw types and the model's canonical ones.
add_library(p3ds_import material.cpp)
add_library(p3ds::import ALIAS p3ds_import)
target_link_libraries(p3ds_import PUBLIC p3ds::reader p3ds::model p3ds::core glm::glm PRIVATE p3ds::warnings)
