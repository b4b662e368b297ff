# The WCSPH solver: the orchestration of a step, above sph/ and boundaries/.
wcsph_library(wcsph_solvers DEPS wcsph_sph wcsph_boundaries)
