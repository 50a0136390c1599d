// SPDX-License-Identifier: BSD-3-Clause
#include "gumUnstructuredGridVolumeRepresentation.h"

#include "gumPreIntegratedProjectedTetrahedraMapper.h"
#include "gumTetrahedralRayCastMapper.h"

#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPVRenderView.h>
#include <vtkPointData.h>
#include <vtkProcessModule.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolumeRepresentationPreprocessor.h>

vtkStandardNewMacro(gumUnstructuredGridVolumeRepresentation);

gumUnstructuredGridVolumeRepresentation::gumUnstructuredGridVolumeRepresentation()
  : GumMapper(vtkSmartPointer<gumPreIntegratedProjectedTetrahedraMapper>::New()),
    GumRayCastMapper(vtkSmartPointer<gumTetrahedralRayCastMapper>::New())
{
  this->AddVolumeMapper(GetGumRayCastMapperName(), this->GumRayCastMapper);
  // VTK's own mappers are registered after construction by the proxy's si_class
  // (vtkSIUnstructuredGridVolumeRepresentationProxy); gum's is the default.
  this->AddVolumeMapper(GetGumMapperName(), this->GumMapper);
  this->SetActiveVolumeMapper(GetGumMapperName());
}

gumUnstructuredGridVolumeRepresentation::~gumUnstructuredGridVolumeRepresentation() = default;

int gumUnstructuredGridVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    this->WarnAboutFXAA();
  }
  return 1;
}

void gumUnstructuredGridVolumeRepresentation::WarnAboutFXAA()
{
  vtkPVRenderView* view = vtkPVRenderView::SafeDownCast(this->GetView());
  vtkAbstractVolumeMapper* active = this->GetActiveVolumeMapper();
  if (this->WarnedAboutFXAA || !view || !view->GetUseFXAA() ||
    !view->GetUseDistributedRenderingForRender() ||
    (active != this->GumMapper.Get() && active != this->GumRayCastMapper.Get()))
  {
    return;
  }
  this->WarnedAboutFXAA = true;
  // one message where the user reads it: the client (GUI, pvpython), or rank 0 of pvbatch;
  // the servers' ranks stay silent
  const int type = vtkProcessModule::GetProcessType();
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (type != vtkProcessModule::PROCESS_CLIENT &&
    (type != vtkProcessModule::PROCESS_BATCH ||
      (controller && controller->GetLocalProcessId() != 0)))
  {
    return;
  }
  vtkWarningMacro(
    "gum Volume in a distributed render with the view's FXAA on: ParaView applies FXAA to the "
    "composited image of a parallel or client/server render (not to a serial one), which "
    "blurs the volume's silhouettes and sharp features away from the serial picture (up to "
    "50/255 measured). Turn FXAA off for the serial picture: view.UseFXAA = 0, or the render "
    "view's FXAA setting (Settings > Render View).");
}

int gumUnstructuredGridVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  this->PrepareGumMapper();
  return 1;
}

void gumUnstructuredGridVolumeRepresentation::PrepareGumMapper()
{
  vtkAbstractVolumeMapper* active = this->GetActiveVolumeMapper();
  const bool pt = active == this->GumMapper.Get();
  if (!pt && active != this->GumRayCastMapper.Get())
  {
    return;
  }
  // on several MPI ranks the view redistributes the data for ordered compositing (new arrays
  // on every rank), so the render would build again what was prepared here: measured 3 builds
  // per rank with the prepare step in Plugin.VolumeRepresentation.MPI's 2-rank run, 2 without
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    return;
  }
  // the grid the render's piece is a shallow copy of (vtkPVDataDeliveryManager), on the
  // processes that have data; the mapper reports what is wrong with it at its render
  vtkUnstructuredGrid* grid =
    vtkUnstructuredGrid::SafeDownCast(this->Preprocessor->GetOutputDataObject(0));
  if (!grid || grid->GetNumberOfCells() == 0 || grid->GetNumberOfPoints() == 0)
  {
    return;
  }
  // the scalars UpdateMapperParameters will select (point scalars only: gum renders no others)
  vtkInformation* info = this->GetInputArrayInformation(0);
  if (!info || !info->Has(vtkDataObject::FIELD_NAME()) ||
    !info->Has(vtkDataObject::FIELD_ASSOCIATION()) ||
    info->Get(vtkDataObject::FIELD_ASSOCIATION()) != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return;
  }
  std::string name = info->Get(vtkDataObject::FIELD_NAME());
  if (this->UseSeparateOpacityArray)
  {
    name += "_and_opacity"; // vtkVolumeRepresentation::AppendOpacityComponent
  }
  vtkDataArray* scalars = grid->GetPointData()->GetArray(name.c_str());
  if (!scalars)
  {
    return;
  }
  // only while preparing: a ProgressEvent of this representation during a render is what
  // must not happen (see the class documentation)
  const unsigned long tag = active->AddObserver(vtkCommand::ProgressEvent, this,
    &gumUnstructuredGridVolumeRepresentation::ForwardPrepareProgress);
  this->SetProgressText(
    pt ? "gum Volume: mesh model and sort tables" : "gum Volume: mesh model and cell layout");
  if (pt)
  {
    this->GumMapper->PrepareData(grid, scalars);
  }
  else
  {
    this->GumRayCastMapper->PrepareData(grid, scalars);
  }
  this->SetProgressText(nullptr);
  active->RemoveObserver(tag);
}

void gumUnstructuredGridVolumeRepresentation::ForwardPrepareProgress(
  vtkObject* caller, unsigned long, void*)
{
  if (vtkAlgorithm* mapper = vtkAlgorithm::SafeDownCast(caller))
  {
    this->UpdateProgress(mapper->GetProgress());
  }
}

gumPreIntegratedProjectedTetrahedraMapper* gumUnstructuredGridVolumeRepresentation::GetGumMapper()
{
  return this->GumMapper;
}

gumTetrahedralRayCastMapper* gumUnstructuredGridVolumeRepresentation::GetGumRayCastMapper()
{
  return this->GumRayCastMapper;
}

int gumUnstructuredGridVolumeRepresentation::GetGumRayCastLastRays()
{
  return static_cast<int>(this->GumRayCastMapper->GetLastRays());
}

// The mapper's own MTime makes the next render use a changed option; the representation's
// data need not be re-delivered, so it is not marked modified.
void gumUnstructuredGridVolumeRepresentation::SetMode(int mode)
{
  this->GumMapper->SetMode(mode);
}

int gumUnstructuredGridVolumeRepresentation::GetMode()
{
  return this->GumMapper->GetMode();
}

void gumUnstructuredGridVolumeRepresentation::SetOpacityMapping(int mapping)
{
  this->GumMapper->SetOpacityMapping(mapping);
  this->GumRayCastMapper->SetOpacityMapping(mapping);
}

int gumUnstructuredGridVolumeRepresentation::GetOpacityMapping()
{
  return this->GumMapper->GetOpacityMapping();
}

void gumUnstructuredGridVolumeRepresentation::SetTableSize(int size)
{
  this->GumMapper->SetTableSize(size);
  this->GumRayCastMapper->SetTableSize(size);
}

int gumUnstructuredGridVolumeRepresentation::GetTableSize()
{
  return this->GumMapper->GetTableSize();
}

void gumUnstructuredGridVolumeRepresentation::SetLengthTableSize(int size)
{
  this->GumMapper->SetLengthTableSize(size);
  this->GumRayCastMapper->SetLengthTableSize(size);
}

int gumUnstructuredGridVolumeRepresentation::GetLengthTableSize()
{
  return this->GumMapper->GetLengthTableSize();
}

void gumUnstructuredGridVolumeRepresentation::SetNumberOfIsoValues(int n)
{
  this->GumMapper->SetNumberOfIsoValues(n);
  this->GumRayCastMapper->SetNumberOfIsoValues(n);
}

int gumUnstructuredGridVolumeRepresentation::GetNumberOfIsoValues()
{
  return this->GumMapper->GetNumberOfIsoValues();
}

void gumUnstructuredGridVolumeRepresentation::SetIsoValue(int i, double value)
{
  // ParaView sets a repeated property as SetNumberOfIsoValues(n), then SetIsoValue(i, v) for
  // i < n; an index past the end grows the list (as vtkContourValues does).
  if (i >= this->GumMapper->GetNumberOfIsoValues())
  {
    this->GumMapper->SetNumberOfIsoValues(i + 1);
  }
  this->GumMapper->SetIsoValue(i, value);
  this->GumRayCastMapper->SetIsoValue(i, value); // flat isosurfaces in the ray caster
}

double gumUnstructuredGridVolumeRepresentation::GetIsoValue(int i)
{
  return this->GumMapper->GetIsoValue(i);
}

void gumUnstructuredGridVolumeRepresentation::SetIsoSurfacesOnly(bool only)
{
  this->GumMapper->SetIsoSurfacesOnly(only);
  this->GumRayCastMapper->SetIsoSurfacesOnly(only);
}

bool gumUnstructuredGridVolumeRepresentation::GetIsoSurfacesOnly()
{
  return this->GumMapper->GetIsoSurfacesOnly();
}

void gumUnstructuredGridVolumeRepresentation::SetIsoSurfaceShading(int shading)
{
  this->GumMapper->SetIsoSurfaceShading(shading);
  // the ray caster shades FLAT or SMOOTH (the PT mapper's TABLE is flat there)
  this->GumRayCastMapper->SetIsoSurfaceShading(shading == 1 ? 1 : 0);
}

int gumUnstructuredGridVolumeRepresentation::GetIsoSurfaceShading()
{
  return this->GumMapper->GetIsoSurfaceShading();
}

void gumUnstructuredGridVolumeRepresentation::SetSortMethod(int method)
{
  this->GumMapper->SetSortMethod(method);
}

int gumUnstructuredGridVolumeRepresentation::GetSortMethod()
{
  return this->GumMapper->GetSortMethod();
}

void gumUnstructuredGridVolumeRepresentation::SetLODBudget(double milliseconds)
{
  this->GumMapper->SetLODBudget(milliseconds);
  this->GumRayCastMapper->SetLODBudget(milliseconds); // its steps per ray while moving
}

double gumUnstructuredGridVolumeRepresentation::GetLODBudget()
{
  return this->GumMapper->GetLODBudget();
}

int gumUnstructuredGridVolumeRepresentation::GetGumLastDrawnCells()
{
  return static_cast<int>(this->GumMapper->GetLastDrawnCells());
}

int gumUnstructuredGridVolumeRepresentation::GetGumNumberOfTableBuilds()
{
  return this->GumMapper->GetNumberOfTableBuilds();
}

int gumUnstructuredGridVolumeRepresentation::GetGumNumberOfSorts()
{
  return this->GumMapper->GetNumberOfSorts();
}

int gumUnstructuredGridVolumeRepresentation::GetGumNumberOfDataBuilds()
{
  return this->GumMapper->GetNumberOfDataBuilds();
}

int gumUnstructuredGridVolumeRepresentation::GetGumRayCastNumberOfDataBuilds()
{
  return this->GumRayCastMapper->GetNumberOfDataBuilds();
}

int gumUnstructuredGridVolumeRepresentation::GetGumLastNumberOfAddedControlPoints()
{
  return this->GumMapper->GetLastNumberOfAddedControlPoints();
}

int gumUnstructuredGridVolumeRepresentation::GetGumMapperOpacityMapping()
{
  return this->GumMapper->GetOpacityMapping();
}

int gumUnstructuredGridVolumeRepresentation::GetGumRayCastMapperOpacityMapping()
{
  return this->GumRayCastMapper->GetOpacityMapping();
}

void gumUnstructuredGridVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GumMapper: " << this->GumMapper.Get() << "\n";
}
