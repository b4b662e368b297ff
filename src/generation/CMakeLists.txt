# Initial particle sets of the generated cases (jumpGenerate): geometry, hydrostatics, and
# the reading of system/jumpGenerateDict into the specs. Below the solver, beside sph.
wcsph_library(wcsph_generation DEPS wcsph_particles wcsph_dictionary wcsph_core)
