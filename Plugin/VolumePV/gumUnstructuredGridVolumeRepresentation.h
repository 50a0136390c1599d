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
  /// Control points the transfer-function conversion added (e.g. for a diverging colour map).
  int GetGumLastNumberOfAddedControlPoints();
  /// The opacity mapping each gum mapper of this process uses (tests).
  int GetGumMapperOpacityMapping();
  int GetGumRayCastMapperOpacityMapping();
  ///@}

protected:
  gumUnstructuredGridVolumeRepresentation();
  ~gumUnstructuredGridVolumeRepresentation() override;

  vtkSmartPointer<gumPreIntegratedProjectedTetrahedraMapper> GumMapper;
  vtkSmartPointer<gumTetrahedralRayCastMapper> GumRayCastMapper;

private:
  gumUnstructuredGridVolumeRepresentation(const gumUnstructuredGridVolumeRepresentation&) = delete;
  void operator=(const gumUnstructuredGridVolumeRepresentation&) = delete;
};

#endif
