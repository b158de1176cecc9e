# One test executable per module: tests/<module>/*.cpp, sharing tests/support/ (doctest main, mesh helpers).
add_library(flowfold_test_support STATIC support/doctest_main.cpp support/cli_support.cpp support/test_models.cpp)
target_link_libraries(flowfold_test_support PUBLIC doctest::doctest flowfold_core)
target_include_directories(flowfold_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(flowfold_test_support PUBLIC
  FLOWFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLOWFOLD_BINARY="$<TARGET_FILE:flowfold>")

foreach(module core mesh unfold flow approx layout render bench cli)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(sources)
    add_executable(test_${module} ${sources})
    # A module's tests build against that module (and what it depends on) only; cli tests run the executable.
    if(module STREQUAL "cli")
      target_link_libraries(test_${module} PRIVATE flowfold_test_support flowfold_lib flowfold_warnings)
      add_dependencies(test_${module} flowfold)
    else()
      target_link_libraries(test_${module} PRIVATE flowfold_test_support flowfold_${module} flowfold_warnings)
    endif()
    # One CTest test per module executable: doctest's own discovery trips on test names with commas.
    add_test(NAME ${module} COMMAND test_${module} --no-version WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
endforeach()
# The face budget's rounds are tested as functions: its sources are part of the executable, not a library.
target_sources(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/face_budget.cpp ${PROJECT_SOURCE_DIR}/src/cli/lengths.cpp)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_cli PRIVATE CLI11::CLI11)
