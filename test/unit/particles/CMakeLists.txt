# Unit tests of src/particles: one line per test program.
wcsph_add_unit_test(particleSetTest ParticleSetTest.cpp LIBS wcsph_particles)
wcsph_add_unit_test(cellListTest CellListTest.cpp LIBS wcsph_particles)
