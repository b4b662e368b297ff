# kernels/, physics/, integration/, neighbours/: nothing above them (doc/architecture.md:
# kernels and physics need only core; neighbours and integration add particles).
wcsph_library(wcsph_sph DIRS kernels physics integration neighbours DEPS wcsph_particles)
# The simd vectors (kernels/Simd.hpp) never cross a call, all pair code is inline: GCC's ABI
# note on 32-byte vectors (-Wpsabi, reported where a template is instantiated, so a pragma
# in the header does not reach it) does not apply, to this library or to its users.
target_compile_options(wcsph_sph PUBLIC -Wno-psabi)
