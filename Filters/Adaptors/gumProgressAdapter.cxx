// SPDX-License-Identifier: BSD-3-Clause
#include "gumProgressAdapter.h"

#include <vtkAlgorithm.h>

bool gumProgressAdapter::Progress(double fraction)
{
  this->Algorithm->UpdateProgress(this->Begin + (this->End - this->Begin) * fraction);
  return !this->Algorithm->GetAbortExecute();
}
