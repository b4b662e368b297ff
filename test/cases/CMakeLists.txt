# Case tests: the real applications on copies of the tutorials (bash scripts in this folder).
# Each script takes the binaries as $<TARGET_FILE:...> so that no install is needed.

set(tutorials ${PROJECT_SOURCE_DIR}/tutorials)

# etc/RunFunctions on its own: the dictionary reader and the wall-time estimate; the Froude
# sweep's summary step on hand-made reportValues.dat files, its plots, its sweepDict errors
# (no binary).
add_test(NAME case.runFunctions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runFunctions.sh ${PROJECT_SOURCE_DIR})
add_test(NAME case.froudeSweepSummary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/froudeSweepSummary.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(case.runFunctions case.froudeSweepSummary PROPERTIES LABELS "case;unit"
                     TIMEOUT 60)

if(TARGET jumpGenerate)
    foreach(case hydraulicJump/fullJump hydraulicJump/undularJump validation/hydrostaticTank
                 validation/wetDamBreak validation/slopingTank stillingBasin/endSill
                 stillingBasin/sluiceGate)
        get_filename_component(name ${case} NAME)
        add_test(NAME generate.${name}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generateTutorial.sh
                         $<TARGET_FILE:jumpGenerate> ${tutorials}/${case})
    endforeach()
    add_test(NAME generate.badDictionary
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generateBadDict.sh
                     $<TARGET_FILE:jumpGenerate> ${tutorials}/hydraulicJump/fullJump)
    add_test(NAME generate.allrunTest.fullJump
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generateAllrun.sh
                     $<TARGET_FILE:jumpGenerate> ${PROJECT_SOURCE_DIR}
                     ${tutorials}/hydraulicJump/fullJump 0.0025)
    add_test(NAME generate.allrunTest.wetDamBreak
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generateAllrun.sh
                     $<TARGET_FILE:jumpGenerate> ${PROJECT_SOURCE_DIR}
                     ${tutorials}/validation/wetDamBreak 0.0025)
    add_test(NAME generate.caseDicts
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generateCaseDicts.sh
                     $<TARGET_FILE:jumpGenerate> ${PROJECT_SOURCE_DIR})
    set_tests_properties(generate.caseDicts generate.fullJump generate.undularJump
                         generate.hydrostaticTank generate.wetDamBreak generate.slopingTank
                         generate.endSill generate.sluiceGate generate.badDictionary
                         generate.allrunTest.fullJump generate.allrunTest.wetDamBreak
                         PROPERTIES LABELS "case;generate" TIMEOUT 120)
endif()

# The tutorials' 'Allrun -test' through jumpGenerate, wcsphFoam, jumpSample and particlesToVTK.
# The hydrostatic tank must also pass its report's targets (jumpSample -check).
if(TARGET wcsphFoam AND TARGET jumpSample AND TARGET particlesToVTK)
    set(apps $<TARGET_FILE:jumpGenerate> $<TARGET_FILE:wcsphFoam> $<TARGET_FILE:jumpSample>
             $<TARGET_FILE:particlesToVTK>)
    add_test(NAME tutorial.hydrostaticTank
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}
                     ${tutorials}/validation/hydrostaticTank ${apps} -check)
    add_test(NAME tutorial.slopingTank
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}
                     ${tutorials}/validation/slopingTank ${apps} -check)
    foreach(case endSill sluiceGate)
        add_test(NAME tutorial.${case}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}
                         ${tutorials}/stillingBasin/${case} ${apps})
    endforeach()
    foreach(case hydraulicJump/fullJump hydraulicJump/undularJump validation/wetDamBreak)
        get_filename_component(name ${case} NAME)
        add_test(NAME tutorial.${name}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}
                         ${tutorials}/${case} ${apps})
    endforeach()
    set_tests_properties(tutorial.hydrostaticTank tutorial.fullJump tutorial.undularJump
                         tutorial.wetDamBreak tutorial.slopingTank tutorial.endSill
                         tutorial.sluiceGate
                         PROPERTIES LABELS "case;tutorial" TIMEOUT 600)
    # The Froude sweep: two coarse, short cases run side by side (Allrun -test).
    add_test(NAME tutorial.froudeSweep
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runFroudeSweep.sh ${PROJECT_SOURCE_DIR}
                     ${tutorials}/hydraulicJump/froudeSweep $<TARGET_FILE:jumpGenerate>
                     $<TARGET_FILE:wcsphFoam> $<TARGET_FILE:jumpSample>)
    set_tests_properties(tutorial.froudeSweep PROPERTIES LABELS "case;tutorial" TIMEOUT 600)
endif()

# Reliability (issue 6): the broken-input corpus (one test per case folder of test/broken/
# cases), SIGKILL at random moments, SIGINT/SIGTERM, exact restart, divergence diagnosis
# and determinism. See doc/reliability.md.
if(TARGET jumpGenerate AND TARGET wcsphFoam AND TARGET jumpSample AND TARGET particlesToVTK)
    set(brokenDir ${PROJECT_SOURCE_DIR}/test/broken)
    file(GLOB brokenCases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${brokenDir}/cases/*)
    foreach(caseDir ${brokenCases})
        if(IS_DIRECTORY ${caseDir})
            get_filename_component(name ${caseDir} NAME)
            add_test(NAME broken.${name}
                     COMMAND bash ${brokenDir}/run.sh
                             -jumpGenerate $<TARGET_FILE:jumpGenerate>
                             -wcsphFoam $<TARGET_FILE:wcsphFoam>
                             -jumpSample $<TARGET_FILE:jumpSample>
                             -particlesToVTK $<TARGET_FILE:particlesToVTK> ${name})
            set_tests_properties(broken.${name} PROPERTIES LABELS "case;broken" TIMEOUT 120)
        endif()
    endforeach()

    set(solverArgs $<TARGET_FILE:jumpGenerate> $<TARGET_FILE:wcsphFoam>)
    add_test(NAME solver.kill
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/solverKill.sh ${solverArgs} 8)
    add_test(NAME solver.signals
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/solverSignals.sh ${solverArgs})
    add_test(NAME solver.restart
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/solverRestart.sh ${solverArgs}
                     ${PROJECT_SOURCE_DIR})
    add_test(NAME solver.divergence
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/solverDivergence.sh ${solverArgs})
    add_test(NAME solver.determinism
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/solverDeterminism.sh ${solverArgs}
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(solver.kill solver.signals solver.restart solver.divergence
                         solver.determinism PROPERTIES LABELS "case;solver" TIMEOUT 600)
    # The forces function object (issue 12): weight, restart without duplicate times, and
    # the parallel sums where MPI was found.
    set(forcesParallel "")
    if(WCSPH_MPI AND TARGET decomposePar)
        set(forcesParallel $<TARGET_FILE:decomposePar>)
    endif()
    add_test(NAME solver.forces
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/solverForces.sh ${solverArgs}
                     ${PROJECT_SOURCE_DIR} ${forcesParallel})
    set_tests_properties(solver.forces PROPERTIES LABELS "case;solver" TIMEOUT 600
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    # wcsphFoam -parallel under mpirun against the serial run (only where MPI was found).
    if(WCSPH_MPI AND TARGET decomposePar AND TARGET reconstructPar)
        add_test(NAME solver.parallel
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/solverParallel.sh ${solverArgs}
                         $<TARGET_FILE:decomposePar> $<TARGET_FILE:reconstructPar>
                         ${PROJECT_SOURCE_DIR})
        # OpenMPI keeps allocations from MPI_Init to exit: LeakSanitizer would report them
        # in the sanitizer build (the other checks of ASan and UBSan stay on).
        set_tests_properties(solver.parallel PROPERTIES LABELS "case;solver;parallel"
                             TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endif()
endif()

# Uniform flow through both buffers: depth and discharge conserved, no particle lost.
if(TARGET wcsphFoam AND TARGET jumpSample)
    add_test(NAME case.uniformChannel
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/uniformChannel.sh
                     ${CMAKE_CURRENT_SOURCE_DIR}/uniformChannel $<TARGET_FILE:jumpGenerate>
                     $<TARGET_FILE:wcsphFoam> $<TARGET_FILE:jumpSample>)
    set_tests_properties(case.uniformChannel PROPERTIES LABELS "case" TIMEOUT 300)
endif()

# The fuzz targets (test/fuzz) replayed without libFuzzer on their seed corpus and on the
# regression inputs (crashes the fuzzers found): plain executables, so that every build,
# the sanitizer one included, keeps the fixed crashes fixed. Fuzzing itself:
# test/fuzz/runFuzzers.sh (clang).
set(fuzzDir ${PROJECT_SOURCE_DIR}/test/fuzz)
if(TARGET wcsph_dictionary AND TARGET wcsph_fields)
    add_executable(dictionaryReplay ${fuzzDir}/DictionaryFuzz.cpp ${fuzzDir}/ReplayMain.cpp)
    target_link_libraries(dictionaryReplay PRIVATE wcsph_dictionary)
    add_executable(fieldsReplay ${fuzzDir}/FieldsFuzz.cpp ${fuzzDir}/ReplayMain.cpp)
    target_link_libraries(fieldsReplay PRIVATE wcsph_fields)
    foreach(name dictionary fields)
        set(inputs ${fuzzDir}/corpus/${name})
        if(IS_DIRECTORY ${fuzzDir}/regressions/${name})
            list(APPEND inputs ${fuzzDir}/regressions/${name})
        endif()
        add_test(NAME fuzz.replay.${name} COMMAND ${name}Replay ${inputs})
        set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS "fuzz" TIMEOUT 120)
    endforeach()
endif()
