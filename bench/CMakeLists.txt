# Google Benchmark programs (bench/README.md: run.sh runs them, compare.sh compares revisions).
# Adding a benchmark is one wcsph_add_benchmark line; every program lands in
# <build>/bench/<name> and is part of the wcsph_benchmarks target that the scripts build.
find_package(benchmark REQUIRED)

add_custom_target(wcsph_benchmarks)

# wcsph_add_benchmark(name source... LIBS lib...)
function(wcsph_add_benchmark name)
    cmake_parse_arguments(B "" "" "LIBS" ${ARGN})
    add_executable(${name} ${B_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark OpenMP::OpenMP_CXX)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
    add_dependencies(wcsph_benchmarks ${name})
endfunction()

wcsph_add_benchmark(KernelBench KernelBench.cpp LIBS wcsph_sph)
wcsph_add_benchmark(NeighbourBench NeighbourBench.cpp LIBS wcsph_sph)
wcsph_add_benchmark(StepBench StepBench.cpp LIBS wcsph_solvers wcsph_generation)
wcsph_add_benchmark(PrecisionBench PrecisionBench.cpp LIBS wcsph_solvers wcsph_generation)
wcsph_add_benchmark(SymmetricPairsBench SymmetricPairsBench.cpp LIBS wcsph_solvers wcsph_generation)
# Not a *Bench: a driver for peak memory (/usr/bin/time -v), determinism and precision checks.
add_executable(stepDriver stepDriver.cpp)
target_link_libraries(stepDriver PRIVATE wcsph_solvers wcsph_generation OpenMP::OpenMP_CXX)
set_target_properties(stepDriver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_dependencies(wcsph_benchmarks stepDriver)
