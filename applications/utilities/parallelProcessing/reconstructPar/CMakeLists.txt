add_executable(reconstructPar reconstructPar.cpp)
target_link_libraries(reconstructPar PRIVATE wcsph_parallel wcsph_fields wcsph_case
                                             wcsph_dictionary wcsph_core)
install(TARGETS reconstructPar DESTINATION bin)
