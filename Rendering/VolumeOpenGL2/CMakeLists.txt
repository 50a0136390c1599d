# OpenGL implementation of gumPreIntegratedProjectedTetrahedraMapper, returned by its New()
# through VTK's object factory once this module is loaded.
set(classes
  gumOpenGLPreIntegratedProjectedTetrahedraMapper
  gumOpenGLPreIntegratedVolumeMapper
  gumOpenGLTetrahedralRayCastMapper)
# GL helpers shared by gum's GL mappers (buffer textures, table textures, off-screen targets,
# shader specialisation): plain C++ classes, not VTK objects, so neither installed nor wrapped.
set(private_classes
  gumOpenGLBufferTexture
  gumOpenGLControlPoints
  gumOpenGLRenderTarget
  gumOpenGLShaderUtilities
  gumOpenGLTableTexture)

vtk_object_factory_declare(
  BASE gumPreIntegratedProjectedTetrahedraMapper
  OVERRIDE gumOpenGLPreIntegratedProjectedTetrahedraMapper)
vtk_object_factory_declare(
  BASE gumTetrahedralRayCastMapper
  OVERRIDE gumOpenGLTetrahedralRayCastMapper)
vtk_object_factory_declare(
  BASE gumPreIntegratedVolumeMapper
  OVERRIDE gumOpenGLPreIntegratedVolumeMapper)
vtk_object_factory_configure(
  SOURCE_FILE factory_source
  HEADER_FILE factory_header
  EXPORT_MACRO "GUMRENDERINGVOLUMEOPENGL2_EXPORT")

set(shader_files
  shaders/gumPreIntegratedPTVS.glsl
  shaders/gumPreIntegratedPTFS.glsl
  shaders/gumPTTablesFS.glsl
  shaders/gumLinearPieceIntegralFS.glsl
  shaders/gumPreIntegratedPTCompositeFS.glsl
  shaders/gumThesisPTVS.glsl
  shaders/gumThesisPTFS.glsl
  shaders/gumRayCastCommonFS.glsl
  shaders/gumRayCastEntryVS.glsl
  shaders/gumRayCastEntryFS.glsl
  shaders/gumRayCastWalkFS.glsl
  shaders/gumIsoCrossingsFS.glsl
  shaders/gumPreIntegratedVolumeVS.glsl
  shaders/gumPreIntegratedVolumeFS.glsl
  shaders/gumAdaptiveTextureLookup.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

# The module header of an IMPLEMENTABLE / IMPLEMENTS module uses VTK_MODULE_AUTOINIT: it
# must include vtkAutoInit.h (VTK sets this property for its own modules).
set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")
vtk_module_add_module(gum::RenderingVolumeOpenGL2
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES ${factory_source} ${shader_sources}
  PRIVATE_HEADERS ${factory_header} ${shader_headers})
vtk_module_link(gum::RenderingVolumeOpenGL2 PRIVATE gumCore)
