// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumProgressAdapter.h
 * @brief The core's progress visitor on a vtkAlgorithm: UpdateProgress, and abort through
 * AbortExecute, so that ParaView's progress bar and abort button work (C++ only).
 */
#ifndef gumProgressAdapter_h
#define gumProgressAdapter_h

#include "gumFiltersAdaptorsModule.h"

#include "gum/Status.h"

class vtkAlgorithm;

/// Progress visitor forwarding to a vtkAlgorithm (UpdateProgress; abort via AbortExecute).
class GUMFILTERSADAPTORS_EXPORT gumProgressAdapter : public gum::ProgressVisitor
{
public:
  explicit gumProgressAdapter(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0)
    : Algorithm(algorithm)
    , Begin(begin)
    , End(end)
  {
  }
  bool Progress(double fraction) override;

private:
  vtkAlgorithm* Algorithm;
  double Begin;
  double End;
};

#endif
