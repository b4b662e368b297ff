# Unit tests of src/sph: one line per test program.
wcsph_add_unit_test(sphKernelTest KernelTest.cpp LIBS wcsph_sph)
wcsph_add_unit_test(sphCandidatesTest CandidatesTest.cpp LIBS wcsph_sph)
wcsph_add_unit_test(sphShiftingTest ShiftingTest.cpp LIBS wcsph_sph)
