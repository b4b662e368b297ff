wcsph_add_unit_test(caseTest TimeFolderTest.cpp TimeTest.cpp TimeControlsTest.cpp LIBS wcsph_case)
