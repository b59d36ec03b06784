# Annotations: the orientation marker's letters against the camera's own projection (no GL),
# the scale bar measured in a picture the annotator drew (headless GL), and end to end through
# `phasecast render`: --no-annotations changes only the annotation boxes, the ED/ES tag on
# real ACDC phases, scenes without a camera open fitted, plane-only scenes count their frames;
# landmark markers at their projected pixels in 3D, slice and plane views.
add_executable(phasecast_annotation_tests AnnotatorTest.cpp)
target_link_libraries(phasecast_annotation_tests PRIVATE phasecast_annotations phasecast_test_support)
gtest_discover_tests(phasecast_annotation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)

add_executable(phasecast_annotation_e2e_tests AnnotatedRenderTest.cpp LandmarkMarkerTest.cpp CycleLabelTest.cpp MeasurementDrawingTest.cpp)
target_link_libraries(phasecast_annotation_e2e_tests PRIVATE phasecast_annotations phasecast_io phasecast_test_support)
target_compile_definitions(phasecast_annotation_e2e_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>")
add_dependencies(phasecast_annotation_e2e_tests phasecast)
gtest_discover_tests(phasecast_annotation_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)
