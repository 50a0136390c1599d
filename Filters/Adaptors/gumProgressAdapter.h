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

/**
 * Progress visitor forwarding to a vtkAlgorithm (UpdateProgress; abort via AbortExecute).
 *
 * An adapter whose range begins at 0 starts an execution: its constructor clears the
 * algorithm's AbortExecute. VTK 9.2 leaves the flag set after an abort, so without this the next
 * Update (after Modified()) would stop at its first progress call and give an empty output;
 * later VTK clears it at the start of every execution. Every gum RequestData builds its first
 * adapter (range from 0) before anything reads the flag. An adapter for a later stage (begin >
 * 0) leaves the flag alone, so an abort asked for between two stages is kept.
 */
class GUMFILTERSADAPTORS_EXPORT gumProgressAdapter : public gum::ProgressVisitor
{
public:
  explicit gumProgressAdapter(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0);
  bool Progress(double fraction) override;

private:
  vtkAlgorithm* Algorithm;
  double Begin;
  double End;
};

#endif
