cmake_minimum_required(VERSION 3.20)
project(wcsphFoam VERSION 0.1.0 LANGUAGES CXX)

# Release by default: this is a solver, a Debug build is 10x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WCSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WCSPH_NATIVE "Tune for the build machine (-march=native)" OFF)
option(WCSPH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WCSPH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(WCSPH_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
    add_compile_options(-O3)
endif()
if(WCSPH_NATIVE)
    add_compile_options(-march=native)
endif()
if(WCSPH_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(GSL REQUIRED)
find_package(OpenMP REQUIRED)
# MPI is optional: without it everything builds and runs serially; with it wcsphFoam takes
# -parallel (mpirun). WCSPH_MPI=OFF forces the serial build on a machine that has MPI.
option(WCSPH_MPI "Build the MPI parallel solver when MPI is found" ON)
if(WCSPH_MPI)
    find_package(MPI COMPONENTS CXX QUIET)
    if(NOT MPI_CXX_FOUND)
        message(STATUS "MPI not found: wcsphFoam -parallel is not built (apt-get install "
                       "libopenmpi-dev openmpi-bin, or ./Allwmake, to add it)")
        set(WCSPH_MPI OFF)
    else()
        message(STATUS "MPI found: wcsphFoam -parallel is built")
    endif()
endif()

# Applications install into <project>/bin, like OpenFOAM's platforms/bin.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
    set(CMAKE_INSTALL_PREFIX "${CMAKE_SOURCE_DIR}" CACHE PATH "Install prefix" FORCE)
endif()

include(cmake/WcsphLibrary.cmake)

# Libraries, in dependency order (see doc/architecture.md).
add_subdirectory(src/core)
add_subdirectory(src/io/format)
add_subdirectory(src/io/dictionary)
add_subdirectory(src/io/case)
add_subdirectory(src/particles)
add_subdirectory(src/generation)
add_subdirectory(src/io/fields)
add_subdirectory(src/sph)
add_subdirectory(src/boundaries)
add_subdirectory(src/solvers/wcsph)
add_subdirectory(src/parallel)
add_subdirectory(src/sampling)

# Applications.
foreach(app
        applications/solvers/wcsphFoam
        applications/utilities/preProcessing/jumpGenerate
        applications/utilities/postProcessing/jumpSample
        applications/utilities/postProcessing/particlesToVTK
        applications/utilities/parallelProcessing/decomposePar
        applications/utilities/parallelProcessing/reconstructPar)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt)
        add_subdirectory(${app})
    endif()
endforeach()

if(WCSPH_BUILD_TESTS)
    enable_testing()
    add_subdirectory(test)
endif()
if(WCSPH_FUZZ)
    add_subdirectory(test/fuzz)
endif()
if(WCSPH_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
endif()
