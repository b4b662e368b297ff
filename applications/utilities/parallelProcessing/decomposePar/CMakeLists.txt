add_executable(decomposePar decomposePar.cpp)
target_link_libraries(decomposePar PRIVATE wcsph_solverSettings wcsph_parallel wcsph_fields
                                           wcsph_case wcsph_dictionary wcsph_core)
install(TARGETS decomposePar DESTINATION bin)
