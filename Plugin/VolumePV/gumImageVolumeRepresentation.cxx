// SPDX-License-Identifier: BSD-3-Clause
#include "gumImageVolumeRepresentation.h"

#include "gumPreIntegratedVolumeMapper.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(gumImageVolumeRepresentation);

gumImageVolumeRepresentation::gumImageVolumeRepresentation()
  : GumMapper(vtkSmartPointer<gumPreIntegratedVolumeMapper>::New())
{
  // the base class drives this->VolumeMapper (input, array, scalar mode) and gives it to its
  // actor in UpdateMapperParameters
  this->VolumeMapper = this->GumMapper;
}

gumImageVolumeRepresentation::~gumImageVolumeRepresentation() = default;

gumPreIntegratedVolumeMapper* gumImageVolumeRepresentation::GetGumMapper()
{
  return this->GumMapper;
}

// The mapper's own MTime makes the next render use a changed option; the representation's
// data need not be re-delivered, so it is not marked modified.
void gumImageVolumeRepresentation::SetGumMode(int mode)
{
  this->GumMapper->SetMode(mode);
}

void gumImageVolumeRepresentation::SetGumSampleDistanceMode(int mode)
{
  this->GumMapper->SetSampleDistanceMode(mode);
}

void gumImageVolumeRepresentation::SetGumSampleDistance(double distance)
{
  this->GumMapper->SetSampleDistance(distance);
}

void gumImageVolumeRepresentation::SetGumOpacityMapping(int mapping)
{
  this->GumMapper->SetOpacityMapping(mapping);
}

void gumImageVolumeRepresentation::SetGumTableSize(int size)
{
  this->GumMapper->SetTableSize(size);
}

void gumImageVolumeRepresentation::SetGumEarlyTerminationOpacity(double opacity)
{
  this->GumMapper->SetEarlyTerminationOpacity(opacity);
}

void gumImageVolumeRepresentation::SetGumEmptySpaceSkipping(bool skipping)
{
  this->GumMapper->SetEmptySpaceSkipping(skipping);
}

void gumImageVolumeRepresentation::SetGumExactCells(bool exact)
{
  this->GumMapper->SetExactCells(exact);
}

void gumImageVolumeRepresentation::SetGumNumberOfIsoValues(int n)
{
  this->GumMapper->SetNumberOfIsoValues(n);
}

void gumImageVolumeRepresentation::SetGumIsoValue(int i, double value)
{
  this->GumMapper->SetIsoValue(i, value);
}

void gumImageVolumeRepresentation::SetGumIsoSurfacesOnly(bool only)
{
  this->GumMapper->SetIsoSurfacesOnly(only);
}

int gumImageVolumeRepresentation::GetGumLastExactCellBlocks()
{
  return int(this->GumMapper->GetLastExactCellBlocks());
}

void gumImageVolumeRepresentation::SetGumTextureMode(int mode)
{
  this->GumMapper->SetTextureMode(mode);
}

void gumImageVolumeRepresentation::SetGumAdaptiveErrorBound(double bound)
{
  this->GumMapper->SetAdaptiveErrorBound(bound);
}

void gumImageVolumeRepresentation::SetGumAdaptiveBlockSize(int size)
{
  this->GumMapper->SetAdaptiveBlockSize(size);
}

void gumImageVolumeRepresentation::SetGumUseAdaptiveEmptyRange(bool use)
{
  this->GumMapper->SetUseAdaptiveEmptyRange(use);
}

void gumImageVolumeRepresentation::SetGumAdaptiveEmptyRange(double lo, double hi)
{
  this->GumMapper->SetAdaptiveEmptyRange(lo, hi);
}

void gumImageVolumeRepresentation::SetGumAdaptiveEmptyFromTransferFunction(bool use)
{
  this->GumMapper->SetAdaptiveEmptyFromTransferFunction(use);
}

double gumImageVolumeRepresentation::GetGumTextureMemoryBytes()
{
  return this->GumMapper->GetTextureMemoryBytes();
}

double gumImageVolumeRepresentation::GetGumFullTextureMemoryBytes()
{
  return this->GumMapper->GetFullTextureMemoryBytes();
}

double gumImageVolumeRepresentation::GetGumAdaptiveErrorReached()
{
  return this->GumMapper->GetAdaptiveErrorReached();
}

int gumImageVolumeRepresentation::GetGumNumberOfAdaptiveBuilds()
{
  return this->GumMapper->GetNumberOfAdaptiveBuilds();
}

int gumImageVolumeRepresentation::GetGumLastRays()
{
  return static_cast<int>(this->GumMapper->GetLastRays());
}

int gumImageVolumeRepresentation::GetGumNumberOfTextureUploads()
{
  return this->GumMapper->GetNumberOfTextureUploads();
}

double gumImageVolumeRepresentation::GetGumLastSampleDistance()
{
  return this->GumMapper->GetLastSampleDistance();
}

void gumImageVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GumMapper: " << this->GumMapper.Get() << "\n";
}
