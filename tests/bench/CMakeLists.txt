# Bench tier (GL, headless; llvmpipe in CI): the fetch ceiling and the counted samples of the
# benchmark, and the VTK peer (PHASECAST_VTK_PEER) against phasecast's pictures.
add_executable(phasecast_bench_tests BenchReportTest.cpp)
target_link_libraries(phasecast_bench_tests PRIVATE phasecast_bench phasecast_test_support)
gtest_discover_tests(phasecast_bench_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)

if(PHASECAST_VTK_PEER)
  add_executable(phasecast_vtk_peer_tests VtkPeerTest.cpp)
  target_link_libraries(phasecast_vtk_peer_tests PRIVATE phasecast_vtk_peer phasecast_glew_on_egl
                        phasecast_test_support ${CMAKE_DL_LIBS})
  target_link_options(phasecast_vtk_peer_tests PRIVATE "LINKER:--export-dynamic-symbol=glewInit")
  target_compile_definitions(phasecast_vtk_peer_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast-vtk-peer>")
  add_dependencies(phasecast_vtk_peer_tests phasecast-vtk-peer)
  gtest_discover_tests(phasecast_vtk_peer_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
else()
  add_test(NAME VtkPeer.Off
           COMMAND sh -c "echo 'skipped: PHASECAST_VTK_PEER is off (VTK RenderingVolumeOpenGL2 not found or disabled)'; exit 77")
  set_tests_properties(VtkPeer.Off PROPERTIES SKIP_RETURN_CODE 77 LABELS gl)
endif()
