wcsph_add_unit_test(caseTest TimeFolderTest.cpp TimeTest.cpp LIBS wcsph_case)
