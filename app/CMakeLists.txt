add_subdirectory(session)
add_subdirectory(gui)

add_executable(romscope main.cpp analyze.cpp accuracy.cpp demo.cpp sim_command.cpp angle_choice.cpp
               measure.cpp record.cpp gui_command.cpp calibrate.cpp analyze_setup.cpp synth_command.cpp
               pivot.cpp calibrated_setup.cpp records_commands.cpp exam_text.cpp records_cli.cpp
               measure_exam.cpp measure_live.cpp measure_stream.cpp convert.cpp
               grade.cpp grade_cli.cpp grade_text.cpp report.cpp report_signing.cpp verify.cpp report_cli.cpp number_checks.cpp
               command_guard.cpp cli_command.cpp cli_analysis.cpp cli_measure.cpp cli_store.cpp
               cli_device.cpp cli_calibration.cpp cli_files.cpp cli_sim.cpp cli_visualiser.cpp)
target_include_directories(romscope PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(romscope PRIVATE romscope::gui romscope::session romscope::core romscope::grading romscope::report CLI11::CLI11)
romscope_warnings(romscope)
target_compile_definitions(romscope PRIVATE ROMSCOPE_VERSION_STRING="${PROJECT_VERSION}")
