# romscope_core: the measurement core. No window, GL or ImGui in here.
# Each folder is one static library romscope_<folder> (alias romscope::<folder>);
# romscope::core links them all.

add_subdirectory(error)
add_subdirectory(geometry)
add_subdirectory(tracking)
add_subdirectory(joints)
add_subdirectory(io)
add_subdirectory(calibration)
add_subdirectory(ndi)
add_subdirectory(acquisition)
add_subdirectory(measure)
add_subdirectory(sim)
add_subdirectory(exam)
add_subdirectory(grading)
add_subdirectory(records)
add_subdirectory(sign)
add_subdirectory(stream)

add_library(romscope_core INTERFACE)
add_library(romscope::core ALIAS romscope_core)
target_link_libraries(romscope_core INTERFACE romscope::error romscope::geometry romscope::tracking
                      romscope::joints romscope::io romscope::calibration romscope::ndi romscope::acquisition romscope::measure romscope::sim
                      romscope::exam romscope::grading romscope::records romscope::sign romscope::stream)
