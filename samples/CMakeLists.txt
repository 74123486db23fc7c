# Bundled samples: written at build time by p3ds_make_samples with the project's own chunk
# writer (no third-party files) into ${CMAKE_BINARY_DIR}/samples/. samples/figures/ holds the
# figure scene files (used by src/figures).
add_executable(p3ds_make_samples make_samples.cpp)
target_link_libraries(p3ds_make_samples PRIVATE p3ds::writer3ds p3ds::core PNG::PNG p3ds::warnings)

set(P3DS_SAMPLES_DIR ${CMAKE_BINARY_DIR}/samples)
set(P3DS_SAMPLE_FILES
    ${P3DS_SAMPLES_DIR}/phong_scene.3ds
    ${P3DS_SAMPLES_DIR}/materials.mli
    ${P3DS_SAMPLES_DIR}/old_format.3ds
    ${P3DS_SAMPLES_DIR}/CHECKER.PNG)
add_custom_command(
  OUTPUT ${P3DS_SAMPLE_FILES}
  COMMAND p3ds_make_samples ${P3DS_SAMPLES_DIR}
  DEPENDS p3ds_make_samples
  COMMENT "Writing the bundled samples into ${P3DS_SAMPLES_DIR}"
  VERBATIM)
add_custom_target(p3ds_samples ALL DEPENDS ${P3DS_SAMPLE_FILES})
