# Annotations burnt into pictures (orientation marker, phase and time, ED/ES tag, scale bar,
# legend, landmark markers): Dear ImGui's font atlas and draw lists, rendered offscreen into a picture's
# framebuffer by the ImGui OpenGL3 backend. A library of its own beside render/, so that render
# and the lean phasecast-gpu binary stay free of ImGui; it needs no window (headless EGL works).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The annotation font, embedded at build time so that pictures do not depend on the fonts of
# the machine that renders them (fonts-dejavu-core; DejaVu fonts are free to embed).
find_file(PHASECAST_ANNOTATION_FONT DejaVuSans.ttf
          PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/share/fonts/TTF
          DOC "TrueType font of the annotations (fonts-dejavu-core)")
if(NOT PHASECAST_ANNOTATION_FONT)
  message(FATAL_ERROR "DejaVuSans.ttf not found: install fonts-dejavu-core or set PHASECAST_ANNOTATION_FONT")
endif()

add_library(phasecast_annotations STATIC
  AnnotatedView.cpp
  AnnotationContent.cpp
  AnnotationFont.cpp
  AnnotationLayout.cpp
  Annotator.cpp
  LandmarkDrawing.cpp
  MeasurementDrawing.cpp
)
target_include_directories(phasecast_annotations PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(phasecast_annotations PUBLIC phasecast_render PkgConfig::IMGUI ${CMAKE_DL_LIBS})
set_source_files_properties(AnnotationFont.cpp PROPERTIES
  COMPILE_DEFINITIONS "PHASECAST_ANNOTATION_FONT_FILE=\"${PHASECAST_ANNOTATION_FONT}\""
  OBJECT_DEPENDS "${PHASECAST_ANNOTATION_FONT}")
