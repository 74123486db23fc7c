# 3ds2gltf: .3ds / .mli → glTF 2.0 (docs/CLI.md, docs/GLTF.md).
# p3ds::convert: read → scene → write for one file (convert.h), shared with the tests and fuzzers.
add_library(p3ds_convert convert.cpp)
add_library(p3ds::convert ALIAS p3ds_convert)
target_include_directories(p3ds_convert PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(p3ds_convert PUBLIC p3ds::gltf p3ds::scene p3ds::schema p3ds::reader p3ds::core
                      PRIVATE p3ds::warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(p3ds_convert PRIVATE -ffunction-sections -fdata-sections)
endif()
add_executable(3ds2gltf main.cpp tree.cpp)
target_link_libraries(3ds2gltf PRIVATE p3ds::convert p3ds::cli p3ds::core Threads::Threads p3ds::warnings)
# A smaller program maps and faults in fewer pages at start-up (its text is touched here and
# there, 64 KB of fault-around at a time): drop the sections nothing calls (measured: text 3.33 MB
# -> 2.78 MB with the static runtime's own sections alone).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_options(3ds2gltf PRIVATE -Wl,--gc-sections)
endif()
install(TARGETS 3ds2gltf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Start-up dominates small conversions. Measured on the corpus's 5 KB cube (posix_spawn + wait4,
# tests/gltf/spawn_time.c): dynamic 8.3 ms, -static-libstdc++ 5–6 ms, fully static 4–5 ms; the
# dynamic loader's work (mapping libc/libm/libstdc++, relocations, symbol lookup) is most of the
# difference. So link fully static when this system can (Debian's libc6-dev ships libc.a; the
# check links a program using std::thread, which tree mode needs), else at least libstdc++ and
# libgcc (GCC's runtime exception allows both). Never under the sanitizers or fuzzing: ASan and
# UBSan's runtimes do not support static linking.
if(NOT P3DS_SANITIZE AND NOT P3DS_FUZZ)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -static)
  set(CMAKE_REQUIRED_LIBRARIES Threads::Threads)
  check_cxx_source_compiles([=[
#include <cstdio>
#include <thread>
int main() {
  int v = 0;
  std::thread t([&] { v = 1; });
  t.join();
  std::puts(v == 1 ? "ok" : "no");
  return v == 1 ? 0 : 1;
}
]=] P3DS_STATIC_LINK_WORKS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  unset(CMAKE_REQUIRED_LIBRARIES)
  if(P3DS_STATIC_LINK_WORKS)
    target_link_options(3ds2gltf PRIVATE -static)
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_link_options(3ds2gltf PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endif()
