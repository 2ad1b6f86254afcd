add_executable(terratyre_cli main.c cli.c result_table.c cmd_terrains.c cmd_contact.c
  cmd_sinkage.c cmd_sweep.c cmd_distribution.c cmd_simulate.c plot.c plot_figures.c escape.c output_file.c)
set_target_properties(terratyre_cli PROPERTIES OUTPUT_NAME terratyre RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(terratyre_cli PRIVATE terratyre_static)
install(TARGETS terratyre_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
