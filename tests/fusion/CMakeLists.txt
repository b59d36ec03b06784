add_executable(phasecast_fusion_tests
  CardiacEventsTest.cpp
  PhaseClockTest.cpp
  PhaseMappingTest.cpp
  GeometryTest.cpp
  TransferFunctionTest.cpp
  BrickGridTest.cpp
  ViewsTest.cpp
  DefaultViewTest.cpp
  SparseVolumeTest.cpp
  PoseDragTest.cpp
  FanHandlesTest.cpp
  SimilarityMetricsTest.cpp
  RegistrationSamplesTest.cpp
  PlanePlacementTest.cpp
)
target_link_libraries(phasecast_fusion_tests PRIVATE phasecast_fusion phasecast_test_support)
gtest_discover_tests(phasecast_fusion_tests)
