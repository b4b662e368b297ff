# Case tests: the real applications on copies of the tutorials (bash scripts in this folder).
# Each script takes the binaries as $<TARGET_FILE:...> so that no install is needed.

set(tutorials ${PROJECT_SOURCE_DIR}/tutorials)

if(TARGET jumpGenerate)
    foreach(case hydraulicJump/fullJump hydraulicJump/undularJump validation/hydrostaticTank
                 validation/wetDamBreak)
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
                         generate.hydrostaticTank generate.wetDamBreak generate.badDictionary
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
    foreach(case hydraulicJump/fullJump hydraulicJump/undularJump validation/wetDamBreak)
        get_filename_component(name ${case} NAME)
        add_test(NAME tutorial.${name}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}
                         ${tutorials}/${case} ${apps})
    endforeach()
    set_tests_properties(tutorial.hydrostaticTank tutorial.fullJump tutorial.undularJump
                         tutorial.wetDamBreak PROPERTIES LABELS "case;tutorial" TIMEOUT 600)
endif()
