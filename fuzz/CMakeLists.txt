# libFuzzer targets, one per reader, plus fuzz_json_depth (the JSON depth scan against nlohmann's own nesting
# count) and fuzz_gltf_textures (glTF with embedded images, decoded as for printing). fuzz/smoke.sh builds
# them and runs each briefly (CI does, from `sh setup.sh test`); by hand:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DFLOWFOLD_FUZZ=ON -DFLOWFOLD_TESTS=OFF -DFLOWFOLD_BENCH=OFF
#   cmake --build build-fuzz --target fuzz_obj ...   then   build-fuzz/fuzz/fuzz_obj -max_total_time=120 CORPUS_DIR
# Seeds: tests/data/cube, tests/data/gltf, tests/data/fuzz, examples/*.gltf. Only the targets are built (the
# program and the layout need not compile with clang for this).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLOWFOLD_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
# The readers and the code they call are instrumented for coverage and checked by ASan.
foreach(lib flowfold_core flowfold_mesh)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
endforeach()
foreach(format obj stl ply off gltf glb)
  add_executable(fuzz_${format} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE FLOWFOLD_FUZZ_FORMAT=${format})
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${format} PRIVATE flowfold_mesh flowfold_core)
endforeach()

add_executable(fuzz_json_depth fuzz_json_depth.cpp)
target_link_libraries(fuzz_json_depth PRIVATE flowfold_core nlohmann_json::nlohmann_json)
# The texture painter and the image decoders only, not the whole render module (and the unfold and layout
# modules under it): a third of the build's time.
add_executable(fuzz_gltf_textures fuzz_gltf_textures.cpp ${PROJECT_SOURCE_DIR}/src/render/texture.cpp
               ${PROJECT_SOURCE_DIR}/src/render/image_decode.cpp)
target_link_libraries(fuzz_gltf_textures PRIVATE flowfold_mesh flowfold_core PkgConfig::CAIRO PkgConfig::LIBJPEG)
foreach(target fuzz_json_depth fuzz_gltf_textures)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
