// SPDX-License-Identifier: BSD-3-Clause
#include "gumProgressAdapter.h"

#include <vtkAlgorithm.h>

gumProgressAdapter::gumProgressAdapter(vtkAlgorithm* algorithm, double begin, double end)
  : Algorithm(algorithm), Begin(begin), End(end)
{
  if (algorithm && begin <= 0.0)
  {
    algorithm->SetAbortExecute(0); // a new execution (VTK 9.2 keeps the last abort's flag)
  }
}

bool gumProgressAdapter::Progress(double fraction)
{
  this->Algorithm->UpdateProgress(this->Begin + (this->End - this->Begin) * fraction);
  return !this->Algorithm->GetAbortExecute();
}
