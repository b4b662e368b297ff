wcsph_library(wcsph_case DEPS wcsph_format wcsph_dictionary Boost::filesystem)
