# phong3ds: one executable; each subcommand is a cmd_*.cpp that registers itself.
# Keep this executable lean: it must not link OpenImageIO (≈200 ms of start-up); image/ loads
# its OpenImageIO plugin at run time only when a texture or an EXR is involved.
file(GLOB P3DS_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(phong3ds main.cpp ${P3DS_CLI_COMMANDS})
target_link_libraries(phong3ds PRIVATE p3ds::core p3ds::warnings)
# Modules a command uses are linked here as they land (reader, model, schema, scene, tracer, ...).
foreach(lib p3ds_reader p3ds_model p3ds_schema p3ds_scene p3ds_image p3ds_tracer p3ds_figures p3ds_bench)
  if(TARGET ${lib})
    target_link_libraries(phong3ds PRIVATE ${lib})
  endif()
endforeach()
install(TARGETS phong3ds RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
