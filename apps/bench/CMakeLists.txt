# The benchmark (shared by `phasecast bench`) and the lean GPU binary `phasecast-gpu`: render +
# fusion only (no VTK, no OpenCV), small enough to carry to a GPU machine with its libraries.
add_library(phasecast_bench STATIC Benchmark.cpp BenchScenes.cpp)
target_include_directories(phasecast_bench PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(phasecast_bench PUBLIC phasecast_render nlohmann_json::nlohmann_json)

add_executable(phasecast-gpu main.cpp)
target_link_libraries(phasecast-gpu PRIVATE phasecast_bench phasecast_output CLI11::CLI11)
