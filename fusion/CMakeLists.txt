# fusion: the scene as plain data and math. No OpenGL, no file formats.
add_library(phasecast_fusion STATIC
  BrickGrid.cpp
  Camera.cpp
  CardiacEvents.cpp
  Clipping.cpp
  DefaultScene.cpp
  EchoModel.cpp
  FanDetection.cpp
  FanHandles.cpp
  Landmarks.cpp
  LandmarkMarkers.cpp
  MarchTables.cpp
  Measurements.cpp
  MeasurementViews.cpp
  MeasurementPhaseTable.cpp
  Layout.cpp
  PhaseClock.cpp
  PhaseMapping.cpp
  PoseDrag.cpp
  PlaneTexels.cpp
  PlanePose.cpp
  Sector.cpp
  PlanePlacement.cpp
  Phantom.cpp
  RayPick.cpp
  PhantomUltrasound.cpp
  Registration.cpp
  Scene.cpp
  SliceDrawing.cpp
  TrackedSequence.cpp
  SimulatedUltrasound.cpp
  Speckle.cpp
  TransferFunction.cpp
  Views.cpp
  VolumePadding.cpp
  VolumeSequence.cpp
  Workspace.cpp
  registration/SimilarityMetrics.cpp
  registration/MindSsc.cpp
  registration/MindField.cpp
  registration/MindEvaluator.cpp
  registration/GridFilters.cpp
  registration/RegistrationVerdict.cpp
  registration/RegistrationSamples.cpp
  registration/IntensityRegistration.cpp
  registration/PhaseRegistration.cpp
  registration/SimulatedTrials.cpp
  ecg/LiveBeats.cpp
  ecg/QrsDetector.cpp
  registration/RealPairTrials.cpp
)
target_include_directories(phasecast_fusion PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(phasecast_fusion PUBLIC glm::glm Threads::Threads PRIVATE Eigen3::Eigen)

# The registration optimiser: NLopt (BOBYQA). Debian ships two configs named NLoptConfig
# (libnlopt-dev, libnlopt-cxx-dev); either target serves nlopt.hpp, a header over the C API.
find_package(NLopt REQUIRED CONFIG)
if(TARGET NLopt::nlopt)
  target_link_libraries(phasecast_fusion PRIVATE NLopt::nlopt)
else()
  target_link_libraries(phasecast_fusion PRIVATE NLopt::nlopt_cxx)
endif()
