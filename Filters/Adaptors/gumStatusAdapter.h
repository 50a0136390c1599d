// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumStatusAdapter.h
 * @brief A core gum::Status as VTK reports it, and the common start of a filter on tetrahedra
 * (C++ only). The policy (Documentation/architecture.md): an error gives vtkErrorMacro, an empty
 * output and RequestData returns 0; a warning gives vtkWarningMacro; abort gives an empty output.
 */
#ifndef gumStatusAdapter_h
#define gumStatusAdapter_h

#include "gumFiltersAdaptorsModule.h"

#include "gum/Status.h"

#include <initializer_list>

class gumTetMeshAdapter;
class vtkAlgorithm;
class vtkDataObject;
class vtkUnstructuredGrid;

/// What RequestData does after a check: go on, stop with an empty output (return 1), or fail
/// (return 0, after vtkErrorMacro).
enum class gumOutcome
{
  Continue,
  Empty,
  Fail
};

/// The value RequestData returns for an outcome other than Continue.
inline int gumRequestDataResult(gumOutcome outcome)
{
  return outcome == gumOutcome::Fail ? 0 : 1;
}

/**
 * The common start of every filter that needs tetrahedra: an input without cells gives a warning
 * and Empty; non-tetrahedral cells or point ids out of range give an error and Fail; otherwise the
 * adapter's views are set and the result is Continue.
 */
GUMFILTERSADAPTORS_EXPORT gumOutcome gumPrepareTetrahedra(
  vtkAlgorithm* algorithm, vtkUnstructuredGrid* input, gumTetMeshAdapter& adapter);

/**
 * Reports a core status on `algorithm`: Error -> vtkErrorMacro "<what> failed: <message>" and
 * Fail; Warning -> vtkWarningMacro and Continue; Aborted -> Empty; Ok -> Continue.
 */
/// For the filters that need the whole mesh (convexification's convex hull, thesis §4.1, and
/// edge collapse, whose input must be that convexified mesh): under MPI with the cells spread
/// over more than one rank, vtkErrorMacro on every rank (one rank's piece has its own hull, and
/// the pieces' hulls overlap) and Fail; Continue with one process or all cells on one rank.
/// Collective: every rank calls it, before anything that returns early on an empty piece.
GUMFILTERSADAPTORS_EXPORT gumOutcome gumRequireWholeMesh(
  vtkAlgorithm* algorithm, vtkDataObject* input, const char* what);

GUMFILTERSADAPTORS_EXPORT gumOutcome gumCheckStatus(
  vtkAlgorithm* algorithm, const gum::Status& status, const char* what);

/**
 * The end of a RequestData that ran to completion: reports progress 1 and, if an abort was asked
 * for there or at an earlier progress report that nothing checked since (a ProgressEvent
 * observer setting AbortExecute after the core's last check), empties every output, because an
 * aborted execution leaves empty outputs (issue 14: gumConvexify aborted at 0.9 kept its cells).
 * Returns false when it emptied them.
 */
GUMFILTERSADAPTORS_EXPORT bool gumFinishExecution(
  vtkAlgorithm* algorithm, std::initializer_list<vtkDataObject*> outputs);

#endif
