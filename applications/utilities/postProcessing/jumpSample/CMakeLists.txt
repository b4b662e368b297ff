# jumpSample: the case handling is a small library so that the unit tests can drive it.
add_library(jumpSampleCase STATIC SampleSettings.cpp JumpSampleCase.cpp CaseReports.cpp
                           JumpReport.cpp JumpStructureReport.cpp Plots.cpp)
target_include_directories(jumpSampleCase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jumpSampleCase PUBLIC wcsph_sampling wcsph_generation wcsph_dictionary
                                            wcsph_fields wcsph_case)

add_executable(jumpSample jumpSample.cpp)
target_link_libraries(jumpSample PRIVATE jumpSampleCase wcsph_core)
install(TARGETS jumpSample DESTINATION bin)
