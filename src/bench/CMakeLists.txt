# bench: `phong3ds bench` (bench.h) — time against error, parse and conversion throughput, rays
# per second, and the measured gain of every skipped computation (docs/PERFORMANCE.md).
# With -DP3DS_BENCH=OFF none of it is built, and `phong3ds bench` says so (exit 3).
if(NOT P3DS_BENCH)
  return()
endif()
# The generated .3ds inputs (big_file.h): writer3ds only, shared with tests/bench/make_scale_inputs.
add_library(p3ds_bench_inputs big_file.cpp)
add_library(p3ds::bench_inputs ALIAS p3ds_bench_inputs)
target_link_libraries(p3ds_bench_inputs PUBLIC p3ds::writer3ds p3ds::reader glm::glm PRIVATE p3ds::warnings)

add_library(p3ds_bench bench.cpp metrics.cpp svg_plot.cpp scenes.cpp part_render.cpp part_parse.cpp
            part_convert.cpp part_rays.cpp part_skips.cpp part_look.cpp ray_baselines.cpp)
add_library(p3ds::bench ALIAS p3ds_bench)
target_link_libraries(p3ds_bench PUBLIC p3ds::bench_inputs p3ds::core p3ds::image p3ds::tracer p3ds::scene p3ds::reader p3ds::writer3ds p3ds::model glm::glm
                      PRIVATE Threads::Threads p3ds::warnings)
# The look part compares glTF renders: the factors of our writer, names as our writer spells
# them, and the renders' look.json.
target_link_libraries(p3ds_bench PRIVATE p3ds::gltf p3ds::import p3ds::schema nlohmann_json::nlohmann_json)
# Figure scenes, the checker texture and the SVG rasteriser come from the figures module.
target_link_libraries(p3ds_bench PRIVATE p3ds::figures)
target_compile_definitions(p3ds_bench PRIVATE P3DS_BENCH_HAVE_FIGURES=1)
# ray_baselines.cpp times Embree's own calls on the tracer's scene (tracer/embree_scene.h):
# Embree's headers only, as the tracer (libembree3 is dlopen()ed).
target_include_directories(p3ds_bench PRIVATE $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>)
