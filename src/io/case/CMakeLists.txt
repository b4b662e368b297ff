wcsph_library(wcsph_case DEPS wcsph_dictionary Boost::filesystem)
