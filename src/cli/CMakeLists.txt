# everything but main(), shared with the option fuzzer
add_library(tt_cli_objects OBJECT dispatch.c cli.c messages.c values.c run_header.c wheel_options.c read_files.c result_table.c cmd_terrains.c cmd_contact.c
  cmd_sinkage.c cmd_sweep.c cmd_distribution.c cmd_simulate.c simulate_single_track.c cmd_check.c cmd_fit.c cmd_gradeability.c cmd_multipass.c fit_data.c fit_data_finish.c fit_groups.c fit_report.c fit_rmse.c fit_record.c plot_fit.c plot.c plot_figures.c escape.c output_file.c output_format.c options.c
  parallel.c)
find_package(Threads REQUIRED)
target_link_libraries(tt_cli_objects PUBLIC terratyre_static Threads::Threads)
target_include_directories(tt_cli_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(terratyre_cli main.c $<TARGET_OBJECTS:tt_cli_objects>)
set_target_properties(terratyre_cli PROPERTIES OUTPUT_NAME terratyre RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(terratyre_cli PRIVATE terratyre_static Threads::Threads)
install(TARGETS terratyre_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# the man page and the bash/zsh completions, generated from --help
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(cli_docs ${PROJECT_BINARY_DIR}/cli_docs)
  add_custom_command(OUTPUT ${cli_docs}/terratyre.1 ${cli_docs}/terratyre.bash ${cli_docs}/_terratyre
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/cli_docs.sh $<TARGET_FILE:terratyre_cli> ${cli_docs}
    DEPENDS terratyre_cli ${PROJECT_SOURCE_DIR}/tools/cli_docs.sh
    COMMENT "man page and shell completions from --help")
  add_custom_target(terratyre_cli_docs ALL DEPENDS ${cli_docs}/terratyre.1)
  install(FILES ${cli_docs}/terratyre.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${cli_docs}/terratyre.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME terratyre)
  install(FILES ${cli_docs}/_terratyre DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
endif()
