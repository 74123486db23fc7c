# viewer: `phong3ds view` — one self-contained HTML page with three.js, the exact 3ds Max law as
# a ShaderMaterial (assets/phong.frag), the glTF PBR material beside it, and a Blinn Basic
# Parameters panel; the figures gallery uses the same modules for its live panels.
# three.js comes from npm (tests/js/node_modules/three, installed by scripts/setup.sh) and is
# compiled into the program (embed_assets.cmake), so an installed phong3ds needs no node_modules.
set(P3DS_THREE_DIR ${PROJECT_SOURCE_DIR}/tests/js/node_modules/three CACHE PATH "three.js npm package (build/, examples/jsm/)")
if(NOT EXISTS ${P3DS_THREE_DIR}/build/three.core.js)
  message(FATAL_ERROR "viewer: ${P3DS_THREE_DIR} has no three.js: run scripts/setup.sh (npm's three in tests/js), "
                      "or set P3DS_THREE_DIR to an npm 'three' package")
endif()

# name=file pairs; the name is the module specifier (three, three/addons/...) or the asset name.
set(_a ${CMAKE_CURRENT_SOURCE_DIR}/assets)
set(P3DS_VIEWER_ASSETS
    "three/core=${P3DS_THREE_DIR}/build/three.core.js"
    "three=${P3DS_THREE_DIR}/build/three.module.js"
    "three/addons/controls/OrbitControls.js=${P3DS_THREE_DIR}/examples/jsm/controls/OrbitControls.js"
    "three/addons/loaders/GLTFLoader.js=${P3DS_THREE_DIR}/examples/jsm/loaders/GLTFLoader.js"
    "three/addons/utils/BufferGeometryUtils.js=${P3DS_THREE_DIR}/examples/jsm/utils/BufferGeometryUtils.js"
    "three/addons/utils/SkeletonUtils.js=${P3DS_THREE_DIR}/examples/jsm/utils/SkeletonUtils.js"
    "p3ds/phong.js=${_a}/phong.js"
    "p3ds/panel.js=${_a}/panel.js"
    "p3ds/viewer.js=${_a}/viewer.js"
    "p3ds/gallery.js=${_a}/gallery.js"
    "phong.vert=${_a}/phong.vert"
    "phong.frag=${_a}/phong.frag"
    "viewer.css=${_a}/viewer.css"
    "loader.js=${_a}/loader.js")
set(_files)
foreach(pair ${P3DS_VIEWER_ASSETS})
  string(REGEX REPLACE "^[^=]*=" "" f "${pair}")
  list(APPEND _files ${f})
endforeach()
set(_out ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
add_custom_command(
  OUTPUT ${_out}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${_out}" "-DASSETS=${P3DS_VIEWER_ASSETS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "viewer: embedding three.js and the viewer's assets"
  VERBATIM)
# Long string literals are the point of this file (-Wpedantic would flag them).
set_source_files_properties(${_out} PROPERTIES COMPILE_OPTIONS "-Wno-overlength-strings")

add_library(p3ds_viewer assets.cpp page.cpp input.cpp serve.cpp ${_out})
add_library(p3ds::viewer ALIAS p3ds_viewer)
target_include_directories(p3ds_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(p3ds_viewer PUBLIC p3ds::core p3ds::scene nlohmann_json::nlohmann_json
                      PRIVATE p3ds::warnings p3ds::schema p3ds::gltf p3ds::tracer p3ds::reader)
