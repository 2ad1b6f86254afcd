# The FMI 2.0 Co-Simulation FMUs: terratyre_tyre.fmu and terratyre_quarter_car.fmu,
# with binaries/linux64 and, where Debian's mingw-w64 is installed (the
# project's set-up installs it), binaries/win64 cross-compiled from the
# FMU's own sources/ (not in sanitizer builds: the DLL is the same there)
find_program(TT_MINGW_CC x86_64-w64-mingw32-gcc)
set(TT_FMU_WIN64 OFF)
if(TT_MINGW_CC AND NOT TT_SANITIZE)
  set(TT_FMU_WIN64 ON)
endif()
set(TT_FMU_WIN64 ${TT_FMU_WIN64} PARENT_SCOPE)
foreach(model tyre quarter_car)
  set(id terratyre_${model})
  # the binary: the generic fmi2 functions, the model, and the whole core linked in
  add_library(${id} MODULE fmu_instance.c fmu_values.c fmu_state.c fmu_support.c fmu_${model}.c $<TARGET_OBJECTS:tt_objects>)
  set_target_properties(${id} PROPERTIES PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fmu/${id}/binaries/linux64)
  target_include_directories(${id} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
    ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${id} PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
  if(NOT TT_SANITIZE) # the sanitizer runtime comes from the host executable
    target_link_options(${id} PRIVATE -Wl,--no-undefined)
  endif()
  target_link_libraries(${id} PRIVATE m)
  target_compile_options(${id} PRIVATE ${TT_GLIBC_FLOOR_OPTION})
  # modelDescription.xml from the same variable table
  add_executable(${id}_describe fmu_describe.c fmu_instance.c fmu_values.c fmu_state.c fmu_support.c fmu_${model}.c)
  target_include_directories(${id}_describe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${id}_describe PRIVATE terratyre_static)
  set(stage ${PROJECT_BINARY_DIR}/fmu/${id})
  # sources/: the core's folders as they are (its includes name them), the
  # io and FMU files beside them, the public headers under terratyre/, and a
  # CMakeLists.txt that builds it
  set(fmu_c ${TT_CORE_SOURCES} ${TT_IO_SOURCES} src/fmu/fmu_instance.c src/fmu/fmu_values.c src/fmu/fmu_state.c src/fmu/fmu_support.c
    src/fmu/fmu_${model}.c)
  set(fmu_c_abs "")
  set(fmu_c_names "")
  set(fmu_flat "")
  foreach(f ${fmu_c})
    get_filename_component(abs ${f} ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR})
    file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR}/src/core ${abs})
    if(name MATCHES "^\\.\\.")
      get_filename_component(name ${f} NAME)
      list(APPEND fmu_flat ${abs})
    endif()
    list(APPEND fmu_c_abs ${abs})
    list(APPEND fmu_c_names ${name})
  endforeach()
  file(GLOB_RECURSE fmu_core_h ${PROJECT_SOURCE_DIR}/src/core/*.h ${PROJECT_SOURCE_DIR}/src/core/*.inc)
  file(GLOB fmu_h ${PROJECT_SOURCE_DIR}/src/io/*.h ${PROJECT_SOURCE_DIR}/src/fmu/*.h)
  file(GLOB fmu_public ${PROJECT_SOURCE_DIR}/include/terratyre/*.h)
  set(FMU_ID ${id})
  configure_file(sources_CMakeLists.txt ${PROJECT_BINARY_DIR}/fmu/${id}_sources_CMakeLists.txt @ONLY)
  set(win64_commands "")
  if(TT_FMU_WIN64)
    set(win ${PROJECT_BINARY_DIR}/fmu/${id}_win64)
    set(win64_commands
      COMMAND ${CMAKE_COMMAND} -S ${stage}/sources -B ${win} -DCMAKE_BUILD_TYPE=Release
              -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/mingw64_toolchain.cmake > ${win}.log
      COMMAND ${CMAKE_COMMAND} -E env MAKEFLAGS= ${CMAKE_COMMAND} --build ${win} -j 2 >> ${win}.log
      COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/win64
      COMMAND ${CMAKE_COMMAND} -E copy ${win}/${id}.dll ${stage}/binaries/win64/${id}.dll)
  endif()
  add_custom_command(
    OUTPUT ${PROJECT_BINARY_DIR}/${id}.fmu
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}/sources
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/sources/terratyre
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/src/core ${stage}/sources
    COMMAND ${CMAKE_COMMAND} -E copy ${fmu_flat} ${fmu_h} ${CMAKE_CURRENT_SOURCE_DIR}/exports.map ${stage}/sources
    COMMAND ${CMAKE_COMMAND} -E copy ${fmu_public} ${PROJECT_BINARY_DIR}/include/terratyre/version.h
            ${stage}/sources/terratyre
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_BINARY_DIR}/fmu/${id}_sources_CMakeLists.txt
            ${stage}/sources/CMakeLists.txt
    ${win64_commands}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/documentation
    COMMAND ${id}_describe ${stage}/modelDescription.xml ${fmu_c_names}
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/LICENSE ${stage}/documentation/LICENSE.txt
    COMMAND ${CMAKE_COMMAND} -E remove -f ${PROJECT_BINARY_DIR}/${id}.fmu
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${PROJECT_BINARY_DIR}/${id}.fmu
            --format=zip modelDescription.xml binaries documentation sources
    DEPENDS ${id} ${id}_describe ${PROJECT_SOURCE_DIR}/LICENSE ${fmu_c_abs} ${fmu_core_h} ${fmu_h} ${fmu_public}
            ${CMAKE_CURRENT_SOURCE_DIR}/sources_CMakeLists.txt ${CMAKE_CURRENT_SOURCE_DIR}/mingw64_toolchain.cmake
    COMMENT "Packing ${id}.fmu")
  add_custom_target(${id}_fmu ALL DEPENDS ${PROJECT_BINARY_DIR}/${id}.fmu)
  install(FILES ${PROJECT_BINARY_DIR}/${id}.fmu DESTINATION ${CMAKE_INSTALL_DATADIR}/terratyre/fmu)
endforeach()
