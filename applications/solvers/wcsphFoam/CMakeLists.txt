add_executable(wcsphFoam wcsphFoam.cpp SolverSettings.cpp SolverOutput.cpp StartState.cpp)
target_link_libraries(wcsphFoam PRIVATE wcsph_solvers wcsph_fields wcsph_case wcsph_dictionary
                                        wcsph_core)
install(TARGETS wcsphFoam DESTINATION bin)
