# Render tier: the shader expander without GL, then a headless context (llvmpipe in CI):
# every shader variant compiles, GPU pictures match the CPU reference, phases bind by rebinding.
add_executable(phasecast_render_tests
  ShaderPreprocessorTest.cpp
  ShaderVariantsTest.cpp
  RayCastReferenceTest.cpp
  PhaseBindingTest.cpp
  FusionReferenceTest.cpp
  EmptySpaceSkippingTest.cpp
  StreamingTest.cpp
  ResliceReferenceTest.cpp
  RegistrationMetricPassTest.cpp
  ShadingTest.cpp
  ProjectionModesTest.cpp
  LayerClippingTest.cpp
  LayoutRendererTest.cpp
  TextureAccessTest.cpp
  PairedStepsTest.cpp
  GlContextTest.cpp
  PreparedOnceTest.cpp
  SceneLimitsTest.cpp
  MarchParamsTest.cpp
)
target_link_libraries(phasecast_render_tests PRIVATE phasecast_render phasecast_reference phasecast_test_support phasecast_io_volumes)
gtest_discover_tests(phasecast_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)

# A long run of the beating playback path (issue 10): 10,000 frames, no GL error, no leak.
add_executable(phasecast_soak_tests PlaybackSoakTest.cpp)
target_link_libraries(phasecast_soak_tests PRIVATE phasecast_render phasecast_test_support)
gtest_discover_tests(phasecast_soak_tests DISCOVERY_TIMEOUT 60)
phasecast_test_labels(phasecast_soak_tests gl soak)
