# Unit tests of src/parallel (no MPI: the slab logic with an in-process communicator).
wcsph_add_unit_test(parallelDecompositionTest DecompositionTest.cpp LIBS wcsph_parallel)
