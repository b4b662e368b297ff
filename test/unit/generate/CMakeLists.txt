# Unit tests of the initial-condition generator: geometry (src/generation/ChannelGeometry)
# and jumpGenerate's dictionary handling.
wcsph_add_unit_test(channelGeometryTest ChannelGeometryTest.cpp LIBS wcsph_generation)
if(TARGET jumpGenerateCase)
    wcsph_add_unit_test(jumpGenerateCaseTest JumpGenerateCaseTest.cpp LIBS jumpGenerateCase)
    wcsph_add_unit_test(basinGeometryTest BasinGeometryTest.cpp LIBS jumpGenerateCase)
endif()
