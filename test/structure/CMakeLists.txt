# The include structure of src/ (issue 9): no header or source includes a layer above its own
# (test/structure/layers.txt, doc/architecture.md). The fixture test checks that the checker
# itself catches an upward include, with its file and line.
add_test(NAME structure.layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkLayers.sh
                                       ${PROJECT_SOURCE_DIR}/src)
add_test(NAME structure.layersFixture
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkLayersFixture.sh)
set_tests_properties(structure.layers structure.layersFixture PROPERTIES LABELS "unit;structure")
