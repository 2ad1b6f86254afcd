find_library(CMOCKA_LIBRARY cmocka REQUIRED)
find_path(CMOCKA_INCLUDE_DIR cmocka.h REQUIRED)

foreach(name test_terrain_library test_contact test_sinkage test_quarter_car test_hostile_input
             test_model_combinations test_fit test_gradeability test_map_cell test_steering test_single_track)
  add_executable(${name} ${name}.c)
  target_include_directories(${name} PRIVATE ${CMOCKA_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE terratyre_static ${CMOCKA_LIBRARY} m)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# the quarter car's warm-start predictor too (internal header)
target_include_directories(test_quarter_car PRIVATE ${PROJECT_SOURCE_DIR}/src/core)

# the vector kernels against libm and across paths (reads the core's internal header)
add_executable(test_vector_math test_vector_math.c)
target_include_directories(test_vector_math PRIVATE ${CMOCKA_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/src/core)
target_link_libraries(test_vector_math PRIVATE terratyre_static ${CMOCKA_LIBRARY} m)
add_test(NAME test_vector_math COMMAND test_vector_math)

# the integrators against closed forms (internal header)
add_executable(test_ode test_ode.c)
target_include_directories(test_ode PRIVATE ${CMOCKA_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/src/core)
target_link_libraries(test_ode PRIVATE terratyre_static ${CMOCKA_LIBRARY} m)
add_test(NAME test_ode COMMAND test_ode)

# the install, moved, used by a downstream Makefile through pkg-config (a
# plain build: a sanitized library needs its runtime in the downstream link)
if(NOT TT_SANITIZE)
  add_test(NAME install_downstream
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_downstream.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

# stiff runs: the default integrator against the implicit method at rtol 1e-10 on every terrain
add_test(NAME stiff_runs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stiff_runs.py $<TARGET_FILE:terratyre_cli>)

# every choice name accepted by the CLI, the readers and the help (the CLI objects in dry-run mode)
add_executable(test_choices test_choices.c $<TARGET_OBJECTS:tt_cli_objects>)
target_include_directories(test_choices PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_choices PRIVATE tt_cli_objects terratyre_static ${CMOCKA_LIBRARY} m)
add_test(NAME test_choices COMMAND test_choices)

# every public header compiles alone as C11 and as C++17 (a build failure is the test)
enable_language(CXX)
file(GLOB TT_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include/terratyre/*.h)
list(APPEND TT_PUBLIC_HEADERS terratyre/version.h)
set(header_c)
set(header_cxx)
foreach(h ${TT_PUBLIC_HEADERS})
  string(MAKE_C_IDENTIFIER ${h} id)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.c "#include \"${h}\"\nint ${id}_c(void);\nint ${id}_c(void) { return 0; }\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp "#include \"${h}\"\nint ${id}_cxx();\nint ${id}_cxx() { return 0; }\n")
  list(APPEND header_c ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.c)
  list(APPEND header_cxx ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
endforeach()
add_library(headers_alone_c11 OBJECT ${header_c})
set_target_properties(headers_alone_c11 PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
add_library(headers_alone_cxx17 OBJECT ${header_cxx})
set_target_properties(headers_alone_cxx17 PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
foreach(t headers_alone_c11 headers_alone_cxx17)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
endforeach()
add_executable(core_alone core_alone.c)
target_link_libraries(core_alone PRIVATE terratyre_core)
add_test(NAME core_alone COMMAND core_alone)
add_test(NAME code_shape COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/code_shape.py ${PROJECT_SOURCE_DIR})
# dependencies point down the layers and no two files use each other (docs/architecture.md)
add_test(NAME layers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          $<TARGET_OBJECTS:tt_objects> $<TARGET_OBJECTS:tt_cli_objects> $<TARGET_OBJECTS:terratyre_tyre>
          $<TARGET_OBJECTS:terratyre_quarter_car>
  COMMAND_EXPAND_LISTS)
add_test(NAME exported_symbols
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.sh $<TARGET_FILE:terratyre>
          ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)

# every public header after <signal.h> in gnu mode (a build failure is the test)
add_executable(headers_after_signal headers_after_signal.c)
set_target_properties(headers_after_signal PROPERTIES C_EXTENSIONS ON)
target_link_libraries(headers_after_signal PRIVATE terratyre_static)
add_test(NAME headers_after_signal COMMAND headers_after_signal)

# Independent reference: SciPy through Debian's system python3
# the wheel under a slip angle against an independent quad + brentq reference
add_test(NAME scipy_steering
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scipy_steering.py $<TARGET_FILE:terratyre_cli>)
add_test(NAME scipy_reference
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scipy_reference.py $<TARGET_FILE:terratyre_cli>)
# The Python package built against this build (clang + ASan/UBSan in a sanitized build)
add_test(NAME python_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_package.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:terratyre_cli>
          $<IF:$<BOOL:${TT_SANITIZE}>,sanitize,plain>)
# The man page and completions generated from --help (when help2man is there)
if(HELP2MAN)
  add_test(NAME cli_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_docs.sh $<TARGET_FILE:terratyre_cli>
           ${PROJECT_BINARY_DIR}/cli_docs)
endif()
# Every --format and --header read back by csv, json, numpy, pandas and gnuplot
add_test(NAME output_formats
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output_formats.py $<TARGET_FILE:terratyre_cli>)
# The FMU binaries and the shared library load on glibc 2.17 and later
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_test(NAME symbol_floor COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/symbol_floor.sh
           $<TARGET_FILE:terratyre_tyre> $<TARGET_FILE:terratyre_quarter_car> $<TARGET_FILE:terratyre>)
endif()
# The command line as a user drives it
add_test(NAME cli_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_end_to_end.sh $<TARGET_FILE:terratyre_cli>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# terratyre fit: SciPy's least squares on the same data, and the command as a user drives it
add_test(NAME scipy_fit_reference
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scipy_fit_reference.py $<TARGET_FILE:terratyre_cli>)
add_test(NAME fit_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fit_cli.sh $<TARGET_FILE:terratyre_cli> ${PROJECT_SOURCE_DIR})
add_test(NAME fitted_record
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fitted_record.sh $<TARGET_FILE:terratyre_cli> ${PROJECT_SOURCE_DIR})
# slopes: level ground unchanged, the gradeability against the quarter car on the slope
add_test(NAME slope_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slope_cli.sh $<TARGET_FILE:terratyre_cli>)
add_test(NAME signals
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signals.sh $<TARGET_FILE:terratyre_cli> ${PROJECT_SOURCE_DIR})
add_test(NAME hostile_records
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_records.sh $<TARGET_FILE:terratyre_cli> ${PROJECT_SOURCE_DIR})
add_test(NAME no_output_onto_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_output_onto_input.sh $<TARGET_FILE:terratyre_cli> ${PROJECT_SOURCE_DIR})
# multipass: SciPy on the reload law and the pass chain; the command as a user drives it
add_test(NAME scipy_multipass
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scipy_multipass.py $<TARGET_FILE:terratyre_cli>)
add_test(NAME multipass_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/multipass_cli.sh $<TARGET_FILE:terratyre_cli>)
# the quarter car over a path: bump vs the linearised model, a step, soil patches, profile tables
add_test(NAME scipy_path COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scipy_path.py $<TARGET_FILE:terratyre_cli>)
# mobility maps: every cell against the library, 2 workers and a killed worker byte for byte
# (the plain build: Dask's worker processes would need the ASan runtime preloaded)
if(NOT TT_SANITIZE)
  add_test(NAME maps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/maps.sh ${PROJECT_BINARY_DIR})
endif()
add_test(NAME scipy_quarter_car
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scipy_quarter_car.py $<TARGET_FILE:terratyre_cli>)
add_test(NAME examples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples.sh $<TARGET_FILE:terratyre_cli> ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME golden_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden_outputs.py $<TARGET_FILE:terratyre_cli>)
# the README's library example, as a user builds it
add_executable(library_example ${PROJECT_SOURCE_DIR}/examples/library_example.c)
target_link_libraries(library_example PRIVATE terratyre_static)
add_test(NAME library_example COMMAND library_example)
set_tests_properties(library_example PROPERTIES PASS_REGULAR_EXPRESSION "sinks the hub 0\\.0[0-9]+ m")
# a fully static program links against libterratyre.a and runs (the glibc
# symbol pinning is the shared library's and the FMUs' alone); not under
# the sanitizers, whose runtimes do not link statically
if(NOT TT_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_executable(library_example_static ${PROJECT_SOURCE_DIR}/examples/library_example.c)
  target_link_libraries(library_example_static PRIVATE terratyre_static)
  target_link_options(library_example_static PRIVATE -static)
  add_test(NAME library_example_static COMMAND library_example_static)
  set_tests_properties(library_example_static PROPERTIES PASS_REGULAR_EXPRESSION "sinks the hub 0\\.0[0-9]+ m")
endif()
if(NOT TT_SANITIZE)
  add_test(NAME library_example_valgrind
    COMMAND valgrind --quiet --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=all
            $<TARGET_FILE:library_example>)
endif()
add_test(NAME hostile_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input.sh $<TARGET_FILE:terratyre_cli>)
add_test(NAME plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots.sh $<TARGET_FILE:terratyre_cli>)

# FMUs: unzip, check exports, import with the harness (also under valgrind in plain builds)
find_library(EXPAT_LIBRARY expat REQUIRED)
add_executable(fmu_harness fmu_harness.c)
target_link_libraries(fmu_harness PRIVATE terratyre_static ${EXPAT_LIBRARY} ${CMAKE_DL_LIBS} m)
# both modelDescription.xml files against the FMI 2.0 rules
add_test(NAME fmu_model_description
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/model_description.py
          ${PROJECT_BINARY_DIR}/terratyre_tyre.fmu ${PROJECT_BINARY_DIR}/terratyre_quarter_car.fmu)
foreach(model tyre quarter_car)
  add_test(NAME fmu_${model}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fmu_test.sh $<TARGET_FILE:fmu_harness>
            ${PROJECT_BINARY_DIR}/terratyre_${model}.fmu $<TARGET_FILE:terratyre_cli>)
  if(NOT TT_SANITIZE)
    add_test(NAME fmu_${model}_from_sources
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fmu_from_sources.sh $<TARGET_FILE:fmu_harness>
              ${PROJECT_BINARY_DIR}/terratyre_${model}.fmu $<TARGET_FILE:terratyre_cli>)
    add_test(NAME fmu_${model}_valgrind
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fmu_test.sh $<TARGET_FILE:fmu_harness>
              ${PROJECT_BINARY_DIR}/terratyre_${model}.fmu $<TARGET_FILE:terratyre_cli> valgrind)
  endif()
endforeach()

# the win64 DLLs under wine64 against linux64: one host program built twice
add_executable(fmu_runner fmu_runner.c)
target_link_libraries(fmu_runner PRIVATE ${CMAKE_DL_LIBS})
find_program(TT_WINE64 wine64 PATHS /usr/lib/wine NO_DEFAULT_PATH)
if(TT_FMU_WIN64 AND TT_WINE64)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/win64_runner.exe
    COMMAND ${TT_MINGW_CC} -std=c11 -O2 -Wall -Wextra -Werror -D__USE_MINGW_ANSI_STDIO=1
            -o ${CMAKE_CURRENT_BINARY_DIR}/win64_runner.exe ${CMAKE_CURRENT_SOURCE_DIR}/fmu_runner.c
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmu_runner.c ${PROJECT_SOURCE_DIR}/src/fmu/fmi2.h
    COMMENT "Cross-compiling win64_runner.exe")
  add_custom_target(fmu_runner_win64 ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/win64_runner.exe)
  add_test(NAME fmu_windows
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fmu_windows.py $<TARGET_FILE:fmu_runner>
            ${CMAKE_CURRENT_BINARY_DIR}/win64_runner.exe ${TT_WINE64}
            ${PROJECT_BINARY_DIR}/terratyre_tyre.fmu ${PROJECT_BINARY_DIR}/terratyre_quarter_car.fmu)
endif()
# The MATLAB/Octave interface under octave-cli (not in sanitizer builds: matlab/CMakeLists.txt)
if(TARGET terratyre_octave)
  add_test(NAME octave_interface
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/octave_interface.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:terratyre_cli>)
endif()
