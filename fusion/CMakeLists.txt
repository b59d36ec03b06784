# fusion: the scene as plain data and math. No OpenGL, no file formats.
add_library(phasecast_fusion STATIC
  BrickGrid.cpp
  Camera.cpp
  CardiacEvents.cpp
  ColourMaps.cpp
  DefaultScene.cpp
  Landmarks.cpp
  Layout.cpp
  PhaseClock.cpp
  PhaseMapping.cpp
  PlaneTexels.cpp
  Phantom.cpp
  RayPick.cpp
  PhantomUltrasound.cpp
  Registration.cpp
  Scene.cpp
  SliceDrawing.cpp
  TrackedSequence.cpp
  SimulatedUltrasound.cpp
  Speckle.cpp
  SymmetricEigen.cpp
  TransferFunction.cpp
  Views.cpp
  VolumeSequence.cpp
  Workspace.cpp
)
target_include_directories(phasecast_fusion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phasecast_fusion PUBLIC glm::glm Threads::Threads)
