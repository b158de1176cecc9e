# One library, built from one object library per module so that a module and its tests build on their own.
# Each module lists its sources in its own CMakeLists.txt.
add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(unfold)
add_subdirectory(flow)
add_subdirectory(approx)
add_subdirectory(layout)
add_subdirectory(render)
add_subdirectory(bench)

add_library(flowfold_lib INTERFACE)
target_link_libraries(flowfold_lib INTERFACE
  flowfold_bench flowfold_render flowfold_layout flowfold_approx flowfold_flow flowfold_unfold flowfold_mesh flowfold_core)

# The command line: every src/cli/*.cpp is part of the executable (commands register themselves).
file(GLOB FLOWFOLD_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(flowfold ${FLOWFOLD_CLI_SOURCES})
target_link_libraries(flowfold PRIVATE flowfold_lib CLI11::CLI11 flowfold_warnings)

# `cmake --install build` (setup.sh demo does it) puts the command on the PATH: /usr/local/bin/flowfold.
install(TARGETS flowfold RUNTIME DESTINATION bin)
