# Unit tests of the initial-condition generator: geometry (src/boundaries/ChannelGeometry)
# and jumpGenerate's dictionary handling.
wcsph_add_unit_test(channelGeometryTest ChannelGeometryTest.cpp LIBS wcsph_boundaries)
if(TARGET jumpGenerateCase)
    wcsph_add_unit_test(jumpGenerateCaseTest JumpGenerateCaseTest.cpp LIBS jumpGenerateCase)
endif()
