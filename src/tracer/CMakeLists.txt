# tracer: camera, analytic spheres/boxes, Embree meshes (embree_accel.cpp only), lights, shadows,
# sampling, the canonical shading law (model/shading.h), texture maps.
add_library(p3ds_tracer render.cpp embree_accel.cpp surface_maps.cpp presets.cpp output.cpp)
add_library(p3ds::tracer ALIAS p3ds_tracer)
target_sources(p3ds_tracer PRIVATE adaptive.cpp)  # adaptive sampler (tracer/adaptive.h, owned by the bench)
target_link_libraries(p3ds_tracer PUBLIC p3ds::core p3ds::image p3ds::model glm::glm Threads::Threads
                      PRIVATE embree p3ds::warnings)
# scene/scene.h is header-only: the tracer does not link p3ds_scene (JSON, .3ds readers).
