wcsph_library(wcsph_particles DEPS wcsph_core)
