# everything but main(), shared with the option fuzzer
add_library(tt_cli_objects OBJECT dispatch.c cli.c result_table.c cmd_terrains.c cmd_contact.c
  cmd_sinkage.c cmd_sweep.c cmd_distribution.c cmd_simulate.c plot.c plot_figures.c escape.c output_file.c options.c parallel.c)
find_package(Threads REQUIRED)
target_link_libraries(tt_cli_objects PUBLIC terratyre_static Threads::Threads)
target_include_directories(tt_cli_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(terratyre_cli main.c $<TARGET_OBJECTS:tt_cli_objects>)
set_target_properties(terratyre_cli PROPERTIES OUTPUT_NAME terratyre RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(terratyre_cli PRIVATE terratyre_static Threads::Threads)
install(TARGETS terratyre_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
