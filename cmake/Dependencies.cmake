# Third-party packages (Debian 12; installed by scripts/setup.sh). Each is linked privately by
# the one module that uses it: GLM everywhere (header-only maths), nlohmann_json by schema/scene,
# tinygltf by gltf, Embree by the tracer's acceleration file, OpenImageIO by image's plugin.
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIOConfig.cmake points at a missing /usr/include/opencv4; pkg-config is clean.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
if(P3DS_TESTS)
  find_package(GTest REQUIRED)
endif()
if(P3DS_BENCH)
  find_package(benchmark REQUIRED)
endif()
