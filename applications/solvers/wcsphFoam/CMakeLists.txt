# The settings reader is shared with decomposePar (the halo width and the buffers decide
# where slabs may be cut).
add_library(wcsph_solverSettings STATIC SolverSettings.cpp StartState.cpp)
target_include_directories(wcsph_solverSettings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wcsph_solverSettings PUBLIC wcsph_solvers wcsph_generation wcsph_fields wcsph_case
                                                  wcsph_dictionary wcsph_core)

add_executable(wcsphFoam wcsphFoam.cpp SolverOutput.cpp ForceFunctions.cpp)
target_link_libraries(wcsphFoam PRIVATE wcsph_solverSettings wcsph_parallel wcsph_solvers
                                        wcsph_fields wcsph_case wcsph_dictionary wcsph_core)
if(WCSPH_MPI)
    target_link_libraries(wcsphFoam PRIVATE wcsph_mpi)
    target_compile_definitions(wcsphFoam PRIVATE WCSPH_WITH_MPI=1)
endif()
install(TARGETS wcsphFoam DESTINATION bin)
