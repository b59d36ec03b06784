# fusion: the scene as plain data and math. No OpenGL, no file formats.
add_library(phasecast_fusion STATIC
  Camera.cpp
  Clipping.cpp
  DefaultScene.cpp
  EchoModel.cpp
  Landmarks.cpp
  PhaseClock.cpp
  PhaseMapping.cpp
  PlaneTexels.cpp
  Phantom.cpp
  RayPick.cpp
  PhantomUltrasound.cpp
  Registration.cpp
  Scene.cpp
  TrackedSequence.cpp
  SimulatedUltrasound.cpp
  Speckle.cpp
  SymmetricEigen.cpp
  TransferFunction.cpp
  VolumeSequence.cpp
)
target_include_directories(phasecast_fusion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phasecast_fusion PUBLIC glm::glm Threads::Threads)
