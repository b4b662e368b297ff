# Unit tests of src/io/dictionary/DictionaryChecks (typed range and choice reads).
wcsph_add_unit_test(dictionaryChecksTest DictionaryChecksTest.cpp LIBS wcsph_dictionary)
