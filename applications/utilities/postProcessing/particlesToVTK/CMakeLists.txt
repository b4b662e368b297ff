add_executable(particlesToVTK particlesToVTK.cpp)
target_link_libraries(particlesToVTK PRIVATE wcsph_fields wcsph_case)
install(TARGETS particlesToVTK DESTINATION bin)
