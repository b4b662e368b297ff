# Walls and buffers: on top of sph/ (pair functions, the neighbour loop), never below it.
wcsph_library(wcsph_boundaries DEPS wcsph_sph wcsph_particles)
