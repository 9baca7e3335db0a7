add_executable(romscope main.cpp)
target_link_libraries(romscope PRIVATE romscope::core CLI11::CLI11)
romscope_warnings(romscope)
