# The scheme assembles physics, walls and buffers: it sits above boundaries.
wcsph_library(wcsph_schemes DEPS wcsph_sph wcsph_boundaries)
