# The benchmark (shared by `phasecast bench`) and the lean GPU binary `phasecast-gpu`: render +
# fusion + the lean volume readers (phasecast_io_volumes: no VTK, no OpenCV, no GDCM), small
# enough to carry to a GPU machine with its libraries.
add_library(phasecast_bench STATIC Benchmark.cpp BenchScenes.cpp FetchCeiling.cpp LayoutBench.cpp)
target_include_directories(phasecast_bench PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(phasecast_bench PUBLIC phasecast_render nlohmann_json::nlohmann_json)

# phasecast-gpu regmetric reads its pair with the lean readers.
add_library(phasecast_registration_bench STATIC RegistrationBench.cpp)
target_include_directories(phasecast_registration_bench PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(phasecast_registration_bench PUBLIC phasecast_render phasecast_io_volumes nlohmann_json::nlohmann_json)

add_library(phasecast_bench_cli STATIC BenchCli.cpp)
target_link_libraries(phasecast_bench_cli PUBLIC phasecast_bench CLI11::CLI11)

# The live benchmark (`phasecast-gpu live`): the OpenIGTLink stream (phasecast_igtl_stream: no
# VTK, OpenCV or GDCM) into the live texture ring, offscreen.
add_library(phasecast_bench_live STATIC LiveBench.cpp)
target_link_libraries(phasecast_bench_live PUBLIC phasecast_bench phasecast_igtl_stream)

add_executable(phasecast-gpu main.cpp GpuBenchCommand.cpp GpuRegMetricCommand.cpp GpuLiveCommand.cpp)
target_link_libraries(phasecast-gpu PRIVATE phasecast_bench_cli phasecast_registration_bench phasecast_bench_live phasecast_io_volumes phasecast_output)

# The VTK peer (`phasecast-vtk-peer bench --peer vtk`): VTK's GPU ray caster on the same data,
# view, step, transfer function and size, in its own binary so that phasecast-gpu stays lean.
# On by default where VTK's OpenGL volume mapper is installed.
find_package(VTK 9.1 QUIET COMPONENTS RenderingVolumeOpenGL2)
option(PHASECAST_VTK_PEER "Build phasecast-vtk-peer (VTK's GPU ray caster timed beside ours)" ${VTK_FOUND})
if(PHASECAST_VTK_PEER)
  add_subdirectory(vtkpeer)
endif()
