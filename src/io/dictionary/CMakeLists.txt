wcsph_library(wcsph_dictionary DEPS wcsph_core Boost::boost)
