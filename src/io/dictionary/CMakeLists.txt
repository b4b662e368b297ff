wcsph_library(wcsph_dictionary DEPS wcsph_core wcsph_format Boost::boost)
