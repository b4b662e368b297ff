wcsph_add_unit_test(fieldsTest ParticleFieldsTest.cpp VtkWriterTest.cpp LIBS wcsph_fields)

# The particlesToVTK application on a small hand-made case.
if(TARGET particlesToVTK)
    wcsph_add_unit_test(particlesToVTKTest ParticlesToVtkTest.cpp LIBS wcsph_fields wcsph_case)
    target_compile_definitions(particlesToVTKTest
                               PRIVATE PARTICLES_TO_VTK="$<TARGET_FILE:particlesToVTK>")
    add_dependencies(particlesToVTKTest particlesToVTK)
endif()
