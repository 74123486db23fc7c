# tracer: the previewer (render.h), along its pipeline: camera → sampler → intersect (scalar) and
# packet (the SIMD path) → integrator (per-hit shading), over the prepared_scene, driven by
# renderer (Renderer, render()); adaptive sampling (adaptive.h); Embree meshes (embree_*);
# texture maps (surface_maps); per-vertex lighting of meshes (vertex_lighting).
add_library(p3ds_tracer camera.cpp sampler.cpp intersect.cpp packet.cpp integrator.cpp prepared_scene.cpp
            renderer.cpp adaptive.cpp embree_accel.cpp surface_maps.cpp vertex_lighting.cpp)
add_library(p3ds::tracer ALIAS p3ds_tracer)
target_link_libraries(p3ds_tracer PUBLIC p3ds::core p3ds::image p3ds::model glm::glm Threads::Threads
                      PRIVATE ${CMAKE_DL_LIBS} p3ds::warnings)
# The packet loops (packet.cpp, camera.cpp, sampler.cpp) vectorise only when sqrt needs no errno
# check and a division may be if-converted: neither flag changes a result (IEEE rounding is kept; no code here reads
# errno or floating-point exception flags).
# -ffp-contract=off: the AVX2/AVX-512 clones (tracer/simd.h) would otherwise fuse a·b + c into
# FMAs and round differently from the baseline code: an image must not depend on the CPU.
target_compile_options(p3ds_tracer PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -fno-trapping-math -ffp-contract=off>)
# Embree's headers only: embree_accel.cpp dlopen()s libembree3.so.3 when a scene has meshes, so
# programs that render no mesh (swatches, sphere/box figures) never load Embree and TBB.
target_include_directories(p3ds_tracer PRIVATE $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>)
# scene/scene.h is header-only: the tracer does not link p3ds_scene (JSON, .3ds readers).
