// SPDX-License-Identifier: BSD-3-Clause
#include "gumStatusAdapter.h"

#include "gumTetMeshAdapter.h"

#include <vtkAlgorithm.h>
#include <vtkCommunicator.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkMultiProcessController.h>
#include <vtkUnstructuredGrid.h>

#include <string>

gumOutcome gumPrepareTetrahedra(
  vtkAlgorithm* algorithm, vtkUnstructuredGrid* input, gumTetMeshAdapter& adapter)
{
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkWarningWithObjectMacro(algorithm, "The input has no cells; the output is empty.");
    return gumOutcome::Empty;
  }
  std::string error;
  if (!adapter.SetInput(input, error))
  {
    vtkErrorWithObjectMacro(algorithm, << error);
    return gumOutcome::Fail;
  }
  return gumOutcome::Continue;
}

gumOutcome gumRequireWholeMesh(vtkAlgorithm* algorithm, vtkDataObject* input, const char* what)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return gumOutcome::Continue;
  }
  vtkDataSet* ds = vtkDataSet::SafeDownCast(input);
  int mine = (ds && ds->GetNumberOfCells() > 0) ? 1 : 0;
  int holding = 0;
  controller->AllReduce(&mine, &holding, 1, vtkCommunicator::SUM_OP);
  if (holding < 2)
  {
    return gumOutcome::Continue;
  }
  vtkErrorWithObjectMacro(algorithm, << what << " needs the whole mesh on one process, but its "
                                     << "cells are spread over " << holding << " of "
                                     << controller->GetNumberOfProcesses()
                                     << " MPI ranks; the output is empty. Apply it before the "
                                     << "data is distributed (or to data read on one rank).");
  return gumOutcome::Fail;
}

gumOutcome gumCheckStatus(vtkAlgorithm* algorithm, const gum::Status& status, const char* what)
{
  switch (status.code)
  {
    case gum::Status::Code::Ok:
      return gumOutcome::Continue;
    case gum::Status::Code::Warning:
      vtkWarningWithObjectMacro(algorithm, << status.message);
      return gumOutcome::Continue;
    case gum::Status::Code::Aborted:
      return gumOutcome::Empty;
    case gum::Status::Code::Error:
    default:
      vtkErrorWithObjectMacro(algorithm, << what << " failed: " << status.message);
      return gumOutcome::Fail;
  }
}

bool gumFinishExecution(vtkAlgorithm* algorithm, std::initializer_list<vtkDataObject*> outputs)
{
  algorithm->UpdateProgress(1.0);
  if (!algorithm->GetAbortExecute())
  {
    return true;
  }
  for (vtkDataObject* output : outputs)
  {
    if (output)
    {
      output->Initialize();
    }
  }
  return false;
}
