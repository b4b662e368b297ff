wcsph_library(wcsph_sampling DEPS wcsph_particles wcsph_sph GSL::gsl)
