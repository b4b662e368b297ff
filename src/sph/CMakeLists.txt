# kernels/, physics/, integration/: no dependency on io/ (style.md 2.1).
# schemes/ is its own target (it sits above boundaries).
wcsph_library(wcsph_sph DIRS kernels physics integration DEPS wcsph_particles)
