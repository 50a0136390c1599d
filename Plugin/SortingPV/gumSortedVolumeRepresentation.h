// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumSortedVolumeRepresentation
 * @brief ParaView's unstructured-grid volume representation with one more volume mapper,
 * "Projected tetra (gum sort)": VTK's own vtkProjectedTetrahedraMapper driven by
 * gumVisibilitySort instead of vtkCellCenterDepthSort (Kraus 2003 §4.3).
 *
 * In ParaView it is the representation type "Volume (gum exact sort)" of every unstructured
 * grid display. Everything else (transfer functions, LOD, the stock mappers) is inherited. The
 * mapper's visibility sort is exposed: SortMethod, Occlusion, SkipTransparentCells (cells
 * whose whole point-scalar range is transparent under the current opacity function are not
 * drawn), and read-only statistics of the last frame (GetNumberOfSorts counts the sorts
 * actually computed: re-rendering with an unchanged viewpoint costs none).
 *
 * @sa gumVisibilitySort, gum::VisibilitySorter
 */
#ifndef gumSortedVolumeRepresentation_h
#define gumSortedVolumeRepresentation_h

#include "gumSortingPVModule.h" // for export macro

#include <vtkNew.h> // for vtkNew
#include <vtkUnstructuredGridVolumeRepresentation.h>

class gumVisibilitySort;
class vtkProjectedTetrahedraMapper;

class GUMSORTINGPV_EXPORT gumSortedVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static gumSortedVolumeRepresentation* New();
  vtkTypeMacro(gumSortedVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The SelectMapper value of gum's mapper.
  static const char* GetGumMapperName() { return "Projected tetra (gum sort)"; }

  ///@{
  /// Forwarded to gumVisibilitySort (see there): the method (default MPVOC = 2), occlusion
  /// constraints (default automatic = 0).
  void SetSortMethod(int method);
  int GetSortMethod();
  void SetOcclusion(int mode);
  int GetOcclusion();
  ///@}

  ///@{
  /// Skip cells whose whole scalar range is fully transparent (default on). Applies when the
  /// volume is coloured by a point array; otherwise every cell is drawn.
  void SetSkipTransparentCells(bool skip);
  bool GetSkipTransparentCells() { return this->SkipTransparentCells; }
  ///@}

  ///@{
  /// Statistics of the sort in this process (for tests and the information panel).
  vtkIdType GetNumberOfSorts();
  vtkIdType GetNumberOfTraversals();
  vtkIdType GetNumberOfCycles();
  vtkIdType GetNumberOfCellsReturned();
  ///@}

  gumVisibilitySort* GetVisibilitySort() { return this->Sort; }

protected:
  gumSortedVolumeRepresentation();
  ~gumSortedVolumeRepresentation() override;

  /// The stock parameters, then the opacity function and scalar array for the sort.
  void UpdateMapperParameters() override;

  vtkNew<vtkProjectedTetrahedraMapper> GumMapper;
  vtkNew<gumVisibilitySort> Sort;
  bool SkipTransparentCells = true;

private:
  gumSortedVolumeRepresentation(const gumSortedVolumeRepresentation&) = delete;
  void operator=(const gumSortedVolumeRepresentation&) = delete;
};

#endif
