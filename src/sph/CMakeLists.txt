# kernels/, physics/, integration/, schemes/ ; nothing here includes io/.
wcsph_library(wcsph_sph DEPS wcsph_particles)
