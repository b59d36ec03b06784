# Bench tier (GL, headless; llvmpipe in CI): the fetch ceiling and the counted samples of the
# benchmark, and the VTK peer (PHASECAST_VTK_PEER) against phasecast's pictures.
add_executable(phasecast_bench_tests BenchReportTest.cpp LiveBenchTest.cpp)
target_link_libraries(phasecast_bench_tests PRIVATE phasecast_bench phasecast_bench_live phasecast_test_support)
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

# phasecast-gpu bench FILE against the CPU reference in the scene `phasecast render FILE` draws
# (loadScene, from phasecast_app), and the lean binary's closure: no OpenCV, VTK or GDCM.
add_executable(phasecast_gpu_bench_tests GpuBenchFileTest.cpp)
target_link_libraries(phasecast_gpu_bench_tests PRIVATE phasecast_app phasecast_reference phasecast_test_support)
target_compile_definitions(phasecast_gpu_bench_tests PRIVATE PHASECAST_GPU_BINARY="$<TARGET_FILE:phasecast-gpu>")
add_dependencies(phasecast_gpu_bench_tests phasecast-gpu)
gtest_discover_tests(phasecast_gpu_bench_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
add_test(NAME PhasecastGpu.ClosureHasNoOpenCv
         COMMAND sh -c "closure=$(ldd \"$0\") || exit 1; echo \"$closure\"; echo \"$closure\" | grep -q libepoxy || exit 1; ! echo \"$closure\" | grep -E 'libopencv|libvtk|libgdcm'"
                 $<TARGET_FILE:phasecast-gpu>)
set_tests_properties(PhasecastGpu.ClosureHasNoOpenCv PROPERTIES LABELS unit)
