# render: OpenGL 4.5 through libepoxy; headless EGL or a GLFW window. Links neither VTK nor
# OpenCV, so that a renderer-only binary ships with few shared libraries.
add_library(phasecast_render STATIC
  gl/Buffer.cpp
  gl/Framebuffer.cpp
  gl/Program.cpp
  gl/Query.cpp
  gl/Texture.cpp
  GlContext.cpp
  FrameRing.cpp
  LiveTextureRing.cpp
  LivePresenter.cpp
  GpuScene.cpp
  LayoutRenderer.cpp
  FillPass.cpp
  LinePass.cpp
  MarchVariant.cpp
  TextureAccess.cpp
  VolumeFormat.cpp
  RayCaster.cpp
  ReslicePass.cpp
  RegistrationMetricPass.cpp
  SceneFit.cpp
  SceneLimits.cpp
  CurrentContext.cpp
  ShaderPreprocessor.cpp
  ShaderSources.cpp
  ${PHASECAST_EMBEDDED_SHADERS}
)
add_dependencies(phasecast_render phasecast_shaders)
target_include_directories(phasecast_render PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(phasecast_render PUBLIC phasecast_fusion PkgConfig::EPOXY)

# The CPU reference ray-caster: double precision, the same optical model, no GL.
add_library(phasecast_reference STATIC reference/CpuRayCaster.cpp reference/CpuReslice.cpp)
target_include_directories(phasecast_reference PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(phasecast_reference PUBLIC phasecast_fusion)
