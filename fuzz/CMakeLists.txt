# libFuzzer targets (clang; built with TT_FUZZ=ON together with TT_SANITIZE).
set(TT_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs in the test suite")
foreach(name config torque_series number)
  add_executable(fuzz_${name} fuzz_${name}.c)
  target_link_libraries(fuzz_${name} PRIVATE terratyre_static m)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:fuzz_${name}> ${name}
            ${TT_FUZZ_SECONDS} ${PROJECT_SOURCE_DIR})
endforeach()
add_executable(fuzz_cli_args fuzz_cli_args.c $<TARGET_OBJECTS:tt_cli_objects>)
target_link_libraries(fuzz_cli_args PRIVATE tt_cli_objects terratyre_static m)
target_link_options(fuzz_cli_args PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz_cli_args
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:fuzz_cli_args> cli_args
          ${TT_FUZZ_SECONDS} ${PROJECT_SOURCE_DIR})
# the data files of terratyre fit (the reader lives in the command line)
add_executable(fuzz_fit_data fuzz_fit_data.c $<TARGET_OBJECTS:tt_cli_objects>)
target_link_libraries(fuzz_fit_data PRIVATE tt_cli_objects terratyre_static m)
target_link_options(fuzz_fit_data PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz_fit_data
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:fuzz_fit_data> fit_data
          ${TT_FUZZ_SECONDS} ${PROJECT_SOURCE_DIR})
