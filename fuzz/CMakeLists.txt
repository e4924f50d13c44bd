# libFuzzer targets (clang only). Configure a separate build dir with CMAKE_CXX_COMPILER=clang++ and
# POINSOT_BUILD_FUZZ=ON; fuzz/run.sh does that and runs each target for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "POINSOT_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

function(poinsot_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} poinsot::warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

poinsot_fuzz_target(fuzz_solver poinsot::solver)
poinsot_fuzz_target(fuzz_request poinsot_tools_json)
