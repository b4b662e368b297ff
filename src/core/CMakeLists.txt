wcsph_library(wcsph_core DEPS Eigen3::Eigen OpenMP::OpenMP_CXX)
