// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumUnstructuredGridVolumeRepresentation
 * @brief ParaView's unstructured-grid volume representation with gum's pre-integrated projected
 * tetrahedra mapper added as the volume mapper "gum pre-integrated", and made the active one.
 *
 * Everything else (the preprocessing that tetrahedralises the input, the transfer functions,
 * LOD while interacting, VTK's own mappers "Projected tetra", "Z sweep", "Bunyk ray cast" and
 * "Resample To Image", which ParaView's vtkSIUnstructuredGridVolumeRepresentationProxy adds) is
 * inherited. The mapper is created in the constructor, so every process that instantiates the
 * representation (client, data server, render server) has its own; the ServerManager proxy
 * "gumUnstructuredGridVolumeRepresentation" (Plugin/gumVolume.xml) pushes the mapper's options
 * to all of them, and the images of a client/server session come from the server's copy.
 *
 * The option setters forward to gumPreIntegratedProjectedTetrahedraMapper (see there for their
 * meaning and ranges); the getters of the last frame's statistics let tests read back what the
 * mapper of this process did.
 *
 * Progress: RequestData, after the superclass's preprocessing, has the active gum mapper build
 * what its frames need without OpenGL (PrepareData: mesh model, face adjacency, per-cell data,
 * the sort's phase I; seconds at millions of cells) and reports that as this representation's
 * ProgressEvent (UpdateProgress), in the data-pipeline phase where ParaView's progress handler
 * shows an algorithm's progress (the progress bar, servermanager.SetProgressPrintingEnabled in
 * pvpython). The render then only sorts and uploads, and this representation reports nothing
 * during it: a progress event inside a render lets the GUI repaint while the frame's OpenGL
 * state is half set (issue 15: 'Error in cache state for GL_BLEND', a crash). The mapper's own
 * ProgressEvent still covers its first frame.
 *
 * @sa gumPreIntegratedProjectedTetrahedraMapper, vtkUnstructuredGridVolumeRepresentation
 */
#ifndef gumUnstructuredGridVolumeRepresentation_h
#define gumUnstructuredGridVolumeRepresentation_h

#include "gumVolumePVModule.h" // for export macro

#include <vtkSmartPointer.h> // for vtkSmartPointer
#include <vtkUnstructuredGridVolumeRepresentation.h>

class gumPreIntegratedProjectedTetrahedraMapper;
class gumTetrahedralRayCastMapper;

class GUMVOLUMEPV_EXPORT gumUnstructuredGridVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static gumUnstructuredGridVolumeRepresentation* New();
  vtkTypeMacro(gumUnstructuredGridVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The name of gum's mapper among the representation's volume mappers (SelectMapper value).
  static const char* GetGumMapperName() { return "gum pre-integrated"; }

  /// gum's mapper of this process (never null).
  gumPreIntegratedProjectedTetrahedraMapper* GetGumMapper();

  /// The name of gum's tetrahedral ray caster among the volume mappers (SelectMapper value).
  static const char* GetGumRayCastMapperName() { return "gum ray cast"; }
  /// gum's ray caster of this process (never null); the table sizes are forwarded to it too.
  gumTetrahedralRayCastMapper* GetGumRayCastMapper();
  /// Rays that entered the mesh in the last frame of the ray caster of this process.
  int GetGumRayCastLastRays();

  ///@{
  /// Forwarded to gumPreIntegratedProjectedTetrahedraMapper.
  void SetMode(int mode);
  int GetMode();
  /// Also forwarded to the ray caster (both mappers read the opacity the same way).
  void SetOpacityMapping(int mapping);
  int GetOpacityMapping();
  void SetTableSize(int size);
  int GetTableSize();
  void SetLengthTableSize(int size);
  int GetLengthTableSize();
  void SetNumberOfIsoValues(int n);
  int GetNumberOfIsoValues();
  void SetIsoValue(int i, double value);
  double GetIsoValue(int i);
  void SetIsoSurfacesOnly(bool only);
  bool GetIsoSurfacesOnly();
  void SetIsoSurfaceShading(int shading);
  int GetIsoSurfaceShading();
  void SetSortMethod(int method);
  int GetSortMethod();
  void SetLODBudget(double milliseconds);
  double GetLODBudget();
  ///@}

  ///@{
  /// Statistics of the last frame drawn by the gum mapper of this process (0 before any).
  int GetGumLastDrawnCells();
  int GetGumNumberOfTableBuilds();
  int GetGumNumberOfSorts();
  /// Per-cell data each gum mapper of this process built from an input (PrepareData in
  /// RequestData, or a render that found them out of date).
  int GetGumNumberOfDataBuilds();
  int GetGumRayCastNumberOfDataBuilds();
  /// Control points the transfer-function conversion added (e.g. for a diverging colour map).
  int GetGumLastNumberOfAddedControlPoints();
  /// The opacity mapping each gum mapper of this process uses (tests).
  int GetGumMapperOpacityMapping();
  int GetGumRayCastMapperOpacityMapping();
  ///@}

protected:
  gumUnstructuredGridVolumeRepresentation();
  ~gumUnstructuredGridVolumeRepresentation() override;

  /// The superclass's; at REQUEST_RENDER also WarnAboutFXAA.
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;
  /**
   * Once per representation, on the client (pvbatch: rank 0): a warning when a gum mapper
   * draws in a distributed render (MPI ranks, client/server remote rendering) of a view with
   * FXAA on. ParaView applies FXAA to the composited image of such a render and not to a
   * builtin one, which moves the volume's silhouettes and sharp features off the serial
   * picture (measured up to 50/255; Plugin.VolumeRepresentation.MPI).
   */
  void WarnAboutFXAA();

  /// The superclass's RequestData, then PrepareGumMapper.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// PrepareData of the active gum mapper (none: nothing) on the preprocessed grid with the
  /// scalars the render will select, its progress as this representation's.
  void PrepareGumMapper();

  vtkSmartPointer<gumPreIntegratedProjectedTetrahedraMapper> GumMapper;
  vtkSmartPointer<gumTetrahedralRayCastMapper> GumRayCastMapper;

private:
  /// The mapper's ProgressEvent during PrepareGumMapper as this representation's.
  void ForwardPrepareProgress(vtkObject* caller, unsigned long event, void* data);
  bool WarnedAboutFXAA = false;

  gumUnstructuredGridVolumeRepresentation(const gumUnstructuredGridVolumeRepresentation&) = delete;
  void operator=(const gumUnstructuredGridVolumeRepresentation&) = delete;
};

#endif
