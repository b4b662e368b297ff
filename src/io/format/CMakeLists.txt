wcsph_library(wcsph_format DEPS wcsph_core)
