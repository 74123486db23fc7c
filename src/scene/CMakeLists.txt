# scene: the canonical scene (scene.h), read from scene JSON (scene_json.*) or built from a
# .3ds file (from3ds.*: meshes, lights, camera; smoothing_normals.*: the normals of smoothing
# groups, a pure function of points, triangles and masks).
file(GLOB P3DS_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(p3ds_scene ${P3DS_SCENE_SOURCES})
add_library(p3ds::scene ALIAS p3ds_scene)
target_link_libraries(p3ds_scene PUBLIC p3ds::core p3ds::reader p3ds::import p3ds::model p3ds::schema glm::glm
                      PRIVATE p3ds::warnings nlohmann_json::nlohmann_json)
