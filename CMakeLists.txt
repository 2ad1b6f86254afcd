cmake_minimum_required(VERSION 3.16)
project(terratyre VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TT_BUILD_TESTS "Build the test suite" ON)
option(TT_SCALAR_MATH "Make the default math path the scalar kernels (no vector instructions)" OFF)
option(TT_FUZZ "Build the libFuzzer targets and run them in the tests (clang, with TT_SANITIZE)" OFF)

include(GNUInstallDirs)

add_compile_options(-Wall -Wextra -Werror -Wshadow $<$<COMPILE_LANGUAGE:C>:-Wstrict-prototypes>)
if(TT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# M_PI and friends from <math.h> under strict C11
add_compile_definitions(_DEFAULT_SOURCE)

# Gauss-Legendre tables, generated at build time
add_executable(tt_gen_gauss tools/gen_gauss.c)
target_link_libraries(tt_gen_gauss PRIVATE m)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gauss_table.c
  COMMAND tt_gen_gauss ${CMAKE_CURRENT_BINARY_DIR}/gauss_table.c
  DEPENDS tt_gen_gauss
  COMMENT "Generating Gauss-Legendre tables")

# The core, one folder per layer (docs/architecture.md): each uses only the
# folders listed before it (tests/layers.py checks it)
set(TT_CORE_BASE status.c error.c param.c choice.c version.c)
set(TT_CORE_NUMERICS roots.c ode_common.c ode.c rosenbrock.c ode_adaptive.c symmetric_matrix.c least_squares.c
  vector_math.c vector_math_scalar.c vector_math_baseline.c)
set(TT_CORE_SOIL pressure_law.c terrain.c)
set(TT_CORE_CONTACT tyre.c model.c shape.c stress.c janosi.c stress_combined.c side_wall.c contact_segments.c
  contact_quadrature.c contact.c slip.c max_stress_angle.c pneumatic.c sinkage.c contact_row.c)
set(TT_CORE_STUDIES gradeability.c map_cell.c multipass.c)
set(TT_CORE_VEHICLE vehicle.c torque_input.c path.c path_clearance.c quarter_car.c quarter_car_run.c quarter_car_row.c warm_predictor.c
  single_track.c single_track_run.c)
set(TT_CORE_FIT fit_rows.c fit_setup.c fit.c fit_warnings.c fit_sigma.c fit_resample.c fit_band.c)
set(TT_CORE_CATALOGUE choices.c)
set(TT_CORE_SOURCES)
foreach(layer base numerics soil contact studies vehicle fit catalogue)
  string(TOUPPER ${layer} upper)
  foreach(f ${TT_CORE_${upper}})
    list(APPEND TT_CORE_SOURCES src/core/${layer}/${f})
  endforeach()
endforeach()
list(APPEND TT_CORE_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/gauss_table.c)

# The kernels of src/core/numerics/vector_math_kernels.inc, once per instruction set.
# No -mfma and no contraction: every set does the same roundings, so results
# are bit-identical across them.  AVX2 and AVX-512 sets only on x86-64; the
# CPU decides at run time which one runs.
set(TT_KERNEL_FLAGS -O3 -ffp-contract=off -fno-trapping-math)
set_source_files_properties(src/core/numerics/vector_math_scalar.c PROPERTIES
  COMPILE_OPTIONS "${TT_KERNEL_FLAGS};-fno-tree-vectorize;-fno-tree-slp-vectorize")
set_source_files_properties(src/core/numerics/vector_math_baseline.c PROPERTIES COMPILE_OPTIONS "${TT_KERNEL_FLAGS}")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  list(APPEND TT_CORE_SOURCES src/core/numerics/vector_math_avx2.c src/core/numerics/vector_math_avx512.c)
  set_source_files_properties(src/core/numerics/vector_math_avx2.c PROPERTIES
    COMPILE_OPTIONS "${TT_KERNEL_FLAGS};-mavx2")
  set_source_files_properties(src/core/numerics/vector_math_avx512.c PROPERTIES
    COMPILE_OPTIONS "${TT_KERNEL_FLAGS};-mavx512f;-mavx512dq;-mprefer-vector-width=512")
else()
  add_compile_definitions(TT_PORTABLE_ONLY)
endif()
if(TT_SCALAR_MATH)
  set_property(SOURCE src/core/numerics/vector_math.c APPEND PROPERTY COMPILE_DEFINITIONS TT_SCALAR_MATH=1)
endif()

# terratyre/version.h from project(VERSION)
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/terratyre/version.h @ONLY)

# The built-in terrain library, compiled in so the tool works with no files
set(TT_EMBEDDED_TERRAINS ${CMAKE_CURRENT_BINARY_DIR}/embedded_terrains.c)
add_custom_command(
  OUTPUT ${TT_EMBEDDED_TERRAINS}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/data/terrains.toml
          -DOUTPUT=${TT_EMBEDDED_TERRAINS} -DNAME=tt_embedded_terrains
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/data/terrains.toml ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding data/terrains.toml")

set(TT_IO_SOURCES src/io/config_values.c src/io/config_file.c src/io/terrain_entry.c src/io/terrain_library.c src/io/referenced_file.c src/io/torque_series.c src/io/scenario_file.c src/io/scenario_path.c src/io/setup_sections.c src/io/fitted_record.c ${TT_EMBEDDED_TERRAINS})

# The library: core + io, as object sets (hidden visibility: the shared
# library exports only what TT_API marks).  tt_objects, for the shared
# library and the FMUs, binds libm to the symbol versions of glibc 2.17 on
# x86-64, so those binaries load on older systems; tt_objects_static, for
# libterratyre.a, does not, since a fully static program has only the
# default versions to link against.
set(TT_GLIBC_FLOOR_OPTION "")
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(TT_GLIBC_FLOOR_OPTION -include ${CMAKE_CURRENT_SOURCE_DIR}/src/core/base/glibc_floor.h)
endif()
foreach(objects tt_objects tt_objects_static)
  add_library(${objects} OBJECT ${TT_CORE_SOURCES} ${TT_IO_SOURCES})
  set_target_properties(${objects} PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
  target_include_directories(${objects} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/core ${CMAKE_CURRENT_SOURCE_DIR}/src/io)
endforeach()
target_compile_options(tt_objects PRIVATE ${TT_GLIBC_FLOOR_OPTION})

# The core alone, linked with nothing but libm: the build checks that the
# core needs nothing else (tests/core_alone.c links against it)
add_library(terratyre_core STATIC ${TT_CORE_SOURCES})
target_include_directories(terratyre_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/core)
target_link_libraries(terratyre_core PUBLIC m)

add_library(terratyre SHARED $<TARGET_OBJECTS:tt_objects>)
add_library(terratyre_static STATIC $<TARGET_OBJECTS:tt_objects_static>)
set_target_properties(terratyre PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
set_target_properties(terratyre_static PROPERTIES OUTPUT_NAME terratyre)
foreach(lib terratyre terratyre_static)
  target_include_directories(${lib} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${lib} PUBLIC m)
endforeach()

add_subdirectory(src/cli)
add_subdirectory(bench)
add_subdirectory(src/fmu)
add_subdirectory(matlab)

if(TT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(TT_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()

# Installation: headers, libraries, pkg-config and CMake package config
install(DIRECTORY include/terratyre DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/terratyre)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/terratyre/docs)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/terratyre/examples)
# the built-in library as a template for one's own terrain file
install(FILES data/terrains.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/terratyre)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/terratyre/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/terratyre)
install(TARGETS terratyre terratyre_static EXPORT terratyreTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT terratyreTargets NAMESPACE terratyre:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terratyre)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/terratyreConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/terratyreConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terratyre)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/terratyreConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/terratyreConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/terratyreConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terratyre)
file(RELATIVE_PATH TT_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" TT_PC_TO_PREFIX "${TT_PC_TO_PREFIX}")
configure_file(cmake/terratyre.pc.in ${CMAKE_CURRENT_BINARY_DIR}/terratyre.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/terratyre.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
