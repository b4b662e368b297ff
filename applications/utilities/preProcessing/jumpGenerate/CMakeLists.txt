# jumpGenerate: the case handling is a small library so that the unit tests can drive it.
add_library(jumpGenerateCase STATIC JumpGenerateCase.cpp)
target_include_directories(jumpGenerateCase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jumpGenerateCase PUBLIC wcsph_generation wcsph_dictionary wcsph_fields
                                              wcsph_case)

add_executable(jumpGenerate jumpGenerate.cpp)
target_link_libraries(jumpGenerate PRIVATE jumpGenerateCase wcsph_core)
install(TARGETS jumpGenerate DESTINATION bin)
