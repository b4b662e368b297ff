wcsph_library(wcsph_core DEPS Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_definitions(wcsph_core PUBLIC WCSPH_VERSION="${PROJECT_VERSION}")
