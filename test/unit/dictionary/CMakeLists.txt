# Unit tests of src/io/dictionary (data/ holds the files read by the include and controlDict tests).
wcsph_add_unit_test(dictionaryTest DictionaryTest.cpp HeaderAndTreeTest.cpp LIBS wcsph_dictionary)
