# phasecast-vtk-peer (PHASECAST_VTK_PEER): VTK 9.1's vtkGPUVolumeRayCastMapper timed beside
# phasecast on the benchmark's phantom and view. A binary of its own so that phasecast-gpu
# needs no VTK; render and fusion still link no VTK (only this folder does).
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingVolumeOpenGL2 RenderingOpenGL2 RenderingCore CommonCore
             CommonDataModel)

# The glewInit that makes VTK usable on an EGL context (GlewOnEgl.cpp): an object library, so
# that every executable that links VTK here defines it itself and exports it before libGLEW's.
add_library(phasecast_glew_on_egl OBJECT GlewOnEgl.cpp)
target_link_libraries(phasecast_glew_on_egl PRIVATE VTK::glew)

add_library(phasecast_vtk_peer STATIC VtkVolumeView.cpp PeerBenchmark.cpp PngFile.cpp)
target_include_directories(phasecast_vtk_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phasecast_vtk_peer PUBLIC phasecast_bench
                      PRIVATE VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingCore
                              VTK::CommonDataModel VTK::CommonCore ${CMAKE_DL_LIBS})
# The object factories that give vtkGPUVolumeRayCastMapper and vtkRenderer their OpenGL classes.
vtk_module_autoinit(TARGETS phasecast_vtk_peer MODULES VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2)

add_executable(phasecast-vtk-peer main.cpp)
target_link_libraries(phasecast-vtk-peer PRIVATE phasecast_vtk_peer phasecast_bench_cli phasecast_glew_on_egl
                      ${CMAKE_DL_LIBS})
target_link_options(phasecast-vtk-peer PRIVATE "LINKER:--export-dynamic-symbol=glewInit")
