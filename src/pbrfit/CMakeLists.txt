# pbrfit: the fit of the glTF factors to the Phong swatch (docs/GLTF.md §2.1): the swatch
# evaluated analytically at pixel centres (swatch_eval.h), the objective and the search (fit.h),
# and p3ds-fit-pbr, the developer's program that regenerates src/gltf/pbr_fit_table.inc and
# measures real files (built, not installed: the table is checked in, the converter only reads it).
add_library(p3ds_pbrfit swatch_eval.cpp fit.cpp)
add_library(p3ds::pbrfit ALIAS p3ds_pbrfit)
target_link_libraries(p3ds_pbrfit PUBLIC p3ds::gltf p3ds::scene p3ds::model p3ds::image p3ds::core glm::glm
                      PRIVATE p3ds::warnings)
add_executable(p3ds-fit-pbr fit_pbr_main.cpp)
target_link_libraries(p3ds-fit-pbr PRIVATE p3ds::pbrfit p3ds::import p3ds::reader p3ds::warnings)
