# Unit tests of the sampling library (free surface, hydraulics, profiles, report analyses)
# and of jumpSample's case handling (settings, outputs, targets on synthetic cases).
wcsph_add_unit_test(samplingTest FreeSurfaceTest.cpp HydraulicsTest.cpp DepthProfileTest.cpp
                    AnalysisTest.cpp StructureTest.cpp LIBS wcsph_sampling)
if(TARGET jumpSampleCase)
    wcsph_add_unit_test(jumpSampleCaseTest JumpSampleCaseTest.cpp LIBS jumpSampleCase)
endif()
