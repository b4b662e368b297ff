# The slab decomposition (no MPI needed) and, when MPI is found, its MPI communicator
# (wcsph_mpi): the serial build and the serial solver never need MPI.
add_library(wcsph_parallel STATIC Decomposition.cpp SlabExchange.cpp)
target_include_directories(wcsph_parallel PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wcsph_parallel PUBLIC wcsph_solvers wcsph_case wcsph_dictionary
                                            OpenMP::OpenMP_CXX)
if(WCSPH_MPI)
    add_library(wcsph_mpi STATIC mpi/MpiCommunicator.cpp)
    target_include_directories(wcsph_mpi PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(wcsph_mpi PUBLIC wcsph_parallel MPI::MPI_CXX)
endif()
