// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumImageVolumeRepresentation
 * @brief ParaView's image-data volume representation with gum's pre-integrated volume mapper
 * (gumPreIntegratedVolumeMapper, thesis §5.1) in place of vtkSmartVolumeMapper: the
 * representation "gum Volume" of image data.
 *
 * Everything else (the transfer functions, the colour array, the scalar opacity unit distance,
 * the outline while interacting) is inherited from vtkImageVolumeRepresentation, which drives its
 * mapper through vtkVolumeMapper's interface (array selection, scalar mode); the options of
 * vtkSmartVolumeMapper (render mode, blend mode, cropping, 2D transfer functions) do not apply.
 * The mapper is created in the constructor, so every process that instantiates the
 * representation has its own; the ServerManager proxy "gumImageVolumeRepresentation"
 * (Plugin/VolumePV/gumImageVolume.xml) pushes the options to all of them.
 *
 * @sa gumPreIntegratedVolumeMapper, vtkImageVolumeRepresentation
 */
#ifndef gumImageVolumeRepresentation_h
#define gumImageVolumeRepresentation_h

#include "gumVolumePVModule.h" // for export macro

#include <vtkImageVolumeRepresentation.h>
#include <vtkSmartPointer.h> // for vtkSmartPointer

class gumPreIntegratedVolumeMapper;

class GUMVOLUMEPV_EXPORT gumImageVolumeRepresentation : public vtkImageVolumeRepresentation
{
public:
  static gumImageVolumeRepresentation* New();
  vtkTypeMacro(gumImageVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// gum's mapper of this process (never null).
  gumPreIntegratedVolumeMapper* GetGumMapper();

  ///@{
  /// Forwarded to gumPreIntegratedVolumeMapper.
  void SetGumMode(int mode);
  void SetGumSampleDistanceMode(int mode);
  void SetGumSampleDistance(double distance);
  void SetGumOpacityMapping(int mapping);
  void SetGumTableSize(int size);
  void SetGumEarlyTerminationOpacity(double opacity);
  void SetGumEmptySpaceSkipping(bool skipping);
  void SetGumExactCells(bool exact);
  void SetGumNumberOfIsoValues(int n);
  void SetGumIsoValue(int i, double value);
  void SetGumIsoSurfacesOnly(bool only);
  void SetGumTextureMode(int mode);
  void SetGumAdaptiveErrorBound(double bound);
  void SetGumAdaptiveBlockSize(int size);
  void SetGumUseAdaptiveEmptyRange(bool use);
  void SetGumAdaptiveEmptyRange(double lo, double hi);
  void SetGumAdaptiveEmptyFromTransferFunction(bool use);
  ///@}

  ///@{
  /// Statistics of the last frame drawn by the gum mapper of this process (0 before any).
  int GetGumLastRays();
  int GetGumLastExactCellBlocks();
  int GetGumNumberOfTextureUploads();
  double GetGumLastSampleDistance();
  double GetGumTextureMemoryBytes();
  double GetGumFullTextureMemoryBytes();
  double GetGumAdaptiveErrorReached();
  int GetGumNumberOfAdaptiveBuilds();
  ///@}

protected:
  gumImageVolumeRepresentation();
  ~gumImageVolumeRepresentation() override;

  vtkSmartPointer<gumPreIntegratedVolumeMapper> GumMapper;

private:
  gumImageVolumeRepresentation(const gumImageVolumeRepresentation&) = delete;
  void operator=(const gumImageVolumeRepresentation&) = delete;
};

#endif
