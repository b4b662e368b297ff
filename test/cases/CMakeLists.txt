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
