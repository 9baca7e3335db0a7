add_executable(romscope main.cpp analyze.cpp accuracy.cpp demo.cpp sim_command.cpp angle_choice.cpp
               device_source.cpp measure.cpp record.cpp)
target_include_directories(romscope PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(romscope PRIVATE romscope::core CLI11::CLI11)
romscope_warnings(romscope)
