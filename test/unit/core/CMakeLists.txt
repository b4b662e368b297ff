wcsph_add_unit_test(coreTest ArgsTest.cpp ApplicationTest.cpp LIBS wcsph_core)
