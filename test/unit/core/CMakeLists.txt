wcsph_add_unit_test(coreTest ArgsTest.cpp LIBS wcsph_core)
