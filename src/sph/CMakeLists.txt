# kernels/, physics/, integration/, neighbours/: nothing above them (doc/architecture.md:
# kernels and physics need only core; neighbours and integration add particles).
wcsph_library(wcsph_sph DIRS kernels physics integration neighbours DEPS wcsph_particles)
