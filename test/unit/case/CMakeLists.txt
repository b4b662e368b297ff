wcsph_add_unit_test(caseTest TimeFolderTest.cpp LIBS wcsph_case)
