// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumMeshSource
 * @brief The synthetic tetrahedral meshes of the thesis, sized by a cell count and reproducible
 * from a seed.
 *
 * MeshType:
 *  - SPHERE_DISTANCE (Fig. 3.3): the cube [-1, 1]^3, scalar = distance to a sphere (convex);
 *  - TREFOIL_TUBE (Fig. 4.2): a tube around a trefoil knot (non-convex, genus 1);
 *  - HEAT_SINK: gum's look-alike of the (unpublished) HeatSink of Fig. 4.3c and Tables 4.1/4.2,
 *    a block with fins and a closed cubic cavity (non-convex, two boundary surfaces);
 *  - THREE_TET_CYCLE: three interlocked tetrahedra whose visibility order is cyclic, after the
 *    configuration of Williams shown in Fig. 4.21 (gum's own coordinates).
 * Output: a vtkUnstructuredGrid of positively oriented, face-conforming tetrahedra with one point
 * scalar (active). The same (MeshType, TargetNumberOfCells, Seed, Jitter) gives the same mesh.
 * @sa gum::GenerateByName and Data/README.md
 */
#ifndef gumMeshSource_h
#define gumMeshSource_h

#include "gumFiltersSourcesModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class GUMFILTERSSOURCES_EXPORT gumMeshSource : public vtkUnstructuredGridAlgorithm
{
public:
  static gumMeshSource* New();
  vtkTypeMacro(gumMeshSource, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MeshTypes
  {
    SPHERE_DISTANCE = 0,
    TREFOIL_TUBE = 1,
    HEAT_SINK = 2,
    THREE_TET_CYCLE = 3
  };

  ///@{
  /// Which mesh (default TREFOIL_TUBE).
  vtkSetClampMacro(MeshType, int, SPHERE_DISTANCE, THREE_TET_CYCLE);
  vtkGetMacro(MeshType, int);
  ///@}

  ///@{
  /// Approximate number of tetrahedra, [1, 20,000,000] (default 20,000; ignored by the cycle).
  vtkSetClampMacro(TargetNumberOfCells, vtkIdType, 1, 20000000);
  vtkGetMacro(TargetNumberOfCells, vtkIdType);
  ///@}

  ///@{
  /// Seed of the interior-point jitter (default 1).
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /// Interior point jitter as a fraction of the local spacing, [0, 0.25] (default 0).
  vtkSetClampMacro(Jitter, double, 0.0, 0.25);
  vtkGetMacro(Jitter, double);
  ///@}

protected:
  gumMeshSource();
  ~gumMeshSource() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumMeshSource(const gumMeshSource&) = delete;
  void operator=(const gumMeshSource&) = delete;

  int MeshType = TREFOIL_TUBE;
  vtkIdType TargetNumberOfCells = 20000;
  unsigned int Seed = 1;
  double Jitter = 0.0;
};

#endif
