# The libFuzzer targets (configured only with -DMRCR_FUZZ=ON, the `fuzz` preset; run by
# tools/scripts/fuzz.sh). Everything they reach is instrumented for coverage and checked by
# ASan + UBSan (UB aborts, so that libFuzzer records it); only the fuzz binaries link libFuzzer's
# main. The sweep config target compiles the config parser itself (its field reader is the
# model's JsonFields) instead of linking mrcr_runner, which would drag the planner layer and
# everything under it (motion, TBB) into the clang build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MRCR_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: use the `fuzz` preset")
endif()
set(MRCR_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(mrcr_model PRIVATE -fsanitize=fuzzer-no-link ${MRCR_FUZZ_SANITIZERS})

function(mrcr_fuzz_target name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE mrcr_model)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${MRCR_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${MRCR_FUZZ_SANITIZERS})
endfunction()

mrcr_fuzz_target(fuzz_instance)
mrcr_fuzz_target(fuzz_plan)
mrcr_fuzz_target(fuzz_sweep_config ${PROJECT_SOURCE_DIR}/experiments/SweepConfig.cpp)
