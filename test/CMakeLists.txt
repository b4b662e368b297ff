find_package(GTest REQUIRED)
include(GoogleTest)

# wcsph_add_unit_test(name source... LIBS lib...)
function(wcsph_add_unit_test name)
    cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
    add_executable(${name} ${T_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE WCSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # ctest -j2 runs two tests at once on 2 cores: idle OpenMP threads must sleep, not spin.
    gtest_discover_tests(${name} PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=passive
                         DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB unitDirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(d ${unitDirs})
    if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
        add_subdirectory(${d})
    endif()
endforeach()
add_subdirectory(structure)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases/CMakeLists.txt)
    add_subdirectory(cases)
endif()
