# core: diagnostics, exit codes, the texture lookup (paths.h, with name_match.h and
# image_sniff.h), whole-file input (file.h), whole-or-nothing output files, terminal
# progress, heap prefaulting, the worker pool (parallel.h), the float → decimal step of text
# formats (float_text.h), text escaped for HTML (html_text.h), the files a
# program finds beside itself (companion.h), the sRGB transfer functions (srgb.h). Standard
# library only.
add_library(p3ds_core diag.cpp atomic_file.cpp file.cpp progress.cpp paths.cpp name_match.cpp image_sniff.cpp heap.cpp parallel.cpp float_text.cpp html_text.cpp companion.cpp srgb.cpp)
add_library(p3ds::core ALIAS p3ds_core)
target_include_directories(p3ds_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(p3ds_core PUBLIC Threads::Threads PRIVATE p3ds::warnings)
