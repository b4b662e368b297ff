# libFuzzer targets (clang only): one <name>Fuzz executable per parser, with a seed corpus in
# corpus/<name>/. Built when WCSPH_FUZZ is ON and the compiler is clang, either
#   - from the project: add_subdirectory(test/fuzz) in the top-level CMakeLists, or
#   - standalone, as test/fuzz/runFuzzers.sh does: CXX=clang++ cmake -S test/fuzz -B build-fuzz
# Each target compiles its own instrumented copy of the library sources it needs, so the rest
# of the project is built normally.
cmake_minimum_required(VERSION 3.20)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    project(wcsphFuzz LANGUAGES CXX)
    set(CMAKE_CXX_STANDARD 20)
    set(CMAKE_CXX_STANDARD_REQUIRED ON)
    set(CMAKE_CXX_EXTENSIONS OFF)
    option(WCSPH_FUZZ "Build libFuzzer targets (needs clang)" ON)
    add_compile_options(-Wall -Wextra)
endif()

if(NOT WCSPH_FUZZ)
    return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "WCSPH_FUZZ needs clang (configure with CXX=clang++): fuzz targets skipped")
    return()
endif()

get_filename_component(WCSPH_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

set(WCSPH_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                     -fno-omit-frame-pointer -g -O1)

# wcsph_fuzz_library(<target> <src folder relative to src/> [DEPS ...]): instrumented static
# library from the folder's sources (coverage for libFuzzer, ASan, UBSan).
function(wcsph_fuzz_library target folder)
    cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${WCSPH_ROOT}/src/${folder}/*.cpp
                                        ${WCSPH_ROOT}/src/${folder}/*/*.cpp)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${WCSPH_ROOT}/src)
    target_compile_options(${target} PRIVATE ${WCSPH_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
    target_link_libraries(${target} PUBLIC Eigen3::Eigen Boost::boost ${L_DEPS})
endfunction()

# wcsph_add_fuzzer(<name>Fuzz <source> LIBS <fuzz libraries>)
function(wcsph_add_fuzzer name source)
    cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE ${WCSPH_FUZZ_FLAGS} -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE ${F_LIBS})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()

# io/format: regular-file reading and the naming of odd bytes, used by every reader.
wcsph_fuzz_library(wcsph_fuzz_format io/format)
wcsph_fuzz_library(wcsph_fuzz_dictionary io/dictionary DEPS wcsph_fuzz_format)
wcsph_add_fuzzer(dictionaryFuzz DictionaryFuzz.cpp LIBS wcsph_fuzz_dictionary)

# Field-file readers (io/fields) and what they need: particles (ParticleSet), core headers,
# the dictionary library (foamFileHeader, and Dictionary::parseHeader for the FoamFile header). ParticleSet.cpp has OpenMP pragmas: serial here.
wcsph_fuzz_library(wcsph_fuzz_particles particles)
target_compile_options(wcsph_fuzz_particles PRIVATE -Wno-unknown-pragmas)
wcsph_fuzz_library(wcsph_fuzz_fields io/fields DEPS wcsph_fuzz_particles wcsph_fuzz_dictionary)
wcsph_add_fuzzer(fieldsFuzz FieldsFuzz.cpp LIBS wcsph_fuzz_fields)
