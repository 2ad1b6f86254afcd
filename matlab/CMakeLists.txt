# The MATLAB/Octave interface: the gateway built with Octave's mkoctfile
# --mex against libterratyre.a, beside a copy of the +terratyre functions,
# so that one folder (build/matlab) is all addpath needs.  MATLAB users
# build the same sources with matlab/build_mex.m.  Not in sanitizer builds:
# Octave does not load the sanitizer runtime.
find_program(TT_MKOCTFILE mkoctfile)
if(NOT TT_MKOCTFILE OR TT_SANITIZE)
  message(STATUS "terratyre: the Octave interface is not built (mkoctfile missing or a sanitizer build)")
  return()
endif()
set(out ${PROJECT_BINARY_DIR}/matlab)
file(GLOB gateway_sources ${CMAKE_CURRENT_SOURCE_DIR}/mex/*.c)
file(GLOB gateway_headers ${CMAKE_CURRENT_SOURCE_DIR}/mex/*.h)
file(GLOB package_files ${CMAKE_CURRENT_SOURCE_DIR}/+terratyre/*.m)
add_custom_command(
  OUTPUT ${out}/terratyre_mex.mex
  COMMAND ${CMAKE_COMMAND} -E make_directory ${out}/objects
  COMMAND ${CMAKE_COMMAND} -E chdir ${out}/objects ${TT_MKOCTFILE} --mex -Wall -Wextra -Werror -std=c11
          -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include -o ${out}/terratyre_mex.mex
          ${gateway_sources} $<TARGET_FILE:terratyre_static> -lm
  DEPENDS ${gateway_sources} ${gateway_headers} terratyre_static
  COMMENT "Building the Octave MEX gateway (mkoctfile --mex)")
add_custom_command(
  OUTPUT ${out}/+terratyre/contact.m
  COMMAND ${CMAKE_COMMAND} -E remove_directory ${out}/+terratyre
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/+terratyre ${out}/+terratyre
  DEPENDS ${package_files}
  COMMENT "Copying the +terratyre functions beside the gateway")
add_custom_target(terratyre_octave ALL DEPENDS ${out}/terratyre_mex.mex ${out}/+terratyre/contact.m)
