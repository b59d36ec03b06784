# io: files <-> fusion objects. VTK readers, GDCM for DICOM, OpenCV for pictures and video,
# zlib, libdeflate (scene exports) and ISA-L (NIfTI inflate, streaming); two libraries
# (phasecast_io_volumes, lean, and phasecast_io, all).
# One folder per format family: nifti, dicom, meta (MetaImage, NRRD), vtk, video, tracked (PLUS), ecg (WFDB),
# scene (scene files and what they refer to: transforms, landmarks, TFs, poses); the helpers every
# reader shares (errors, input rules, text and JSON fields, geometry, cardiac timing, the format
# dispatch) stay here, and output/ is the output module. Every .cpp in these folders belongs to one
# of the two libraries below (fuzz targets live in tests/fuzz).
find_package(VTK 9.1 REQUIRED COMPONENTS IOImage IOXML CommonCore CommonDataModel)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(LIBISAL REQUIRED IMPORTED_TARGET libisal)

# phasecast_io_volumes: the volume files phasecast reads without VTK, OpenCV or GDCM (NIfTI,
# MetaImage, NRRD, PLUS and Slicer sequences as volumes) with the helpers they share and their
# dispatch (io/VolumeFileReader.h), so that the lean GPU binary phasecast-gpu can read a cine
# and still carry only zlib and libdeflate. The nifti and meta folders belong to it whole (the
# NIfTI writer included: its header is our own); io/ itself less the full dispatch and what reads
# through it.
set(PHASECAST_IO_VOLUME_HEAVY VolumeReader.cpp Describe.cpp)
file(GLOB PHASECAST_IO_VOLUME_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/nifti/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/meta/*.cpp)
list(REMOVE_ITEM PHASECAST_IO_VOLUME_SOURCES ${PHASECAST_IO_VOLUME_HEAVY})
# A scene names live sources by address (io/igtl/IgtlAddress.h): parsed here, without the
# network, for the scene reader and the lean live stream library alike.
list(APPEND PHASECAST_IO_VOLUME_SOURCES igtl/IgtlAddress.cpp)
add_library(phasecast_io_volumes STATIC ${PHASECAST_IO_VOLUME_SOURCES})
target_include_directories(phasecast_io_volumes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phasecast_io_volumes PUBLIC phasecast_fusion phasecast_output nlohmann_json::nlohmann_json
                      PRIVATE ZLIB::ZLIB PkgConfig::LIBDEFLATE PkgConfig::LIBISAL)

# phasecast_io: everything (DICOM, VTK images, video and picture folders, PLUS tracked sequences,
# scene files) over phasecast_io_volumes; readVolumeSequence (io/VolumeReader.h)
# adds those formats to the lean dispatch.
set(PHASECAST_IO_SOURCES ${PHASECAST_IO_VOLUME_HEAVY})
foreach(family IN ITEMS dicom vtk video tracked scene ecg)
  file(GLOB family_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${family}/*.cpp)
  list(APPEND PHASECAST_IO_SOURCES ${family_sources})
endforeach()
add_library(phasecast_io STATIC ${PHASECAST_IO_SOURCES})
target_include_directories(phasecast_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phasecast_io PUBLIC phasecast_io_volumes phasecast_fusion phasecast_output nlohmann_json::nlohmann_json
                      PRIVATE ${VTK_LIBRARIES} ${OpenCV_LIBS} ZLIB::ZLIB PkgConfig::LIBDEFLATE)

# DICOM through GDCM (Debian libgdcm-dev). Its config also declares the gdcm command-line tools,
# which need not be installed: we link only the libraries. GDCM and OpenCV headers are visible
# to users of phasecast_io (its tests write DICOM and video fixtures with them); render and
# fusion do not link phasecast_io.
set(GDCM_SKIP_USE_VTK ON)
find_package(GDCM REQUIRED)
target_link_libraries(phasecast_io PUBLIC gdcmMSFF)
target_include_directories(phasecast_io SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

# Live input over OpenIGTLink (Debian libopenigtlink-dev): its own library, over phasecast_io.
add_subdirectory(igtl)
