// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumTopologyGuidedDownsampling
 * @brief Downsamples an image by 2 per axis and level, keeping the exact values of critical
 * points (thesis §5.2.2); 2x2x2 averaging and subsampling are options of the same filter.
 *
 * Input: a vtkImageData (2D or 3D) with a point array, selected with
 * SetInputArrayToProcess(0, 0, 0, POINTS, name) (default: the active point scalars), any numeric
 * type; Component picks the component of a multi-component array. Cell data is an error.
 *
 * Output port 0: the coarsest level, the selected array under the input's type and name (the
 * selected component only) as its scalars, and every other numeric point array carried: the
 * tuple of the point whose value was selected (TOPOLOGY, SUBSAMPLE), or the component-wise
 * average of the group's tuples where the value is the group's average (rule 2, AVERAGE; integer
 * types rounded); non-numeric arrays are dropped with a warning. An axis of n > 1 points gets ceil(n / 2) points
 * (odd axes: the last group holds one layer), origin + spacing / 2 and 2 * spacing; an axis of
 * one point is kept. The direction matrix is copied.
 * Output port 1 (when GeneratePyramid is on): a vtkMultiBlockDataSet with every level, block 0
 * the input's array as level 0, block l the l-th coarser level (block names "Level l").
 *
 * Method TOPOLOGY (default): per disjoint 2x2x2 group (2x2 in 2D), the value of the most
 * important critical point by the six rules of §5.2.2 (classification redone on every level,
 * gum/CriticalPoints.h), the average if none; with KeepGlobalExtrema (default on) the groups
 * holding the global maximum and minimum select them, so every level keeps the data range.
 * AVERAGE: the group's average (integer types rounded); SUBSAMPLE: the group's first point.
 * NaN points are never selected and skipped by averages. Multithreaded; progress and abort.
 * @sa gum::Downsample, gumCriticalPoints
 */
#ifndef gumTopologyGuidedDownsampling_h
#define gumTopologyGuidedDownsampling_h

#include "gumFiltersImageModule.h"

#include <vtkImageAlgorithm.h>

class vtkMultiBlockDataSet;

class GUMFILTERSIMAGE_EXPORT gumTopologyGuidedDownsampling : public vtkImageAlgorithm
{
public:
  static gumTopologyGuidedDownsampling* New();
  vtkTypeMacro(gumTopologyGuidedDownsampling, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    TOPOLOGY = 0, ///< the six selection rules of thesis §5.2.2
    AVERAGE = 1,  ///< 2x2x2 averaging (the thesis's baseline)
    SUBSAMPLE = 2 ///< the first point of every group
  };
  enum NeighbourhoodTypes
  {
    UNIFORM = 0,      ///< triangulated cuboctahedron / 8-neighbour polygon everywhere (thesis)
    DECOMPOSITION = 1 ///< the actual decomposition's link by point parity
  };

  ///@{
  /// Downsampling method (default TOPOLOGY).
  vtkSetClampMacro(Method, int, TOPOLOGY, SUBSAMPLE);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /// Number of levels (halvings), 1 to 30 (default 1). Ignored when TargetSize > 0.
  vtkSetClampMacro(NumberOfLevels, int, 1, 30);
  vtkGetMacro(NumberOfLevels, int);
  ///@}

  ///@{
  /// When > 0: downsample until no axis has more than TargetSize points (default 0: off).
  vtkSetClampMacro(TargetSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(TargetSize, int);
  ///@}

  ///@{
  /// Link used to classify points (TOPOLOGY only; default UNIFORM, the thesis's choice).
  vtkSetClampMacro(Neighbourhood, int, UNIFORM, DECOMPOSITION);
  vtkGetMacro(Neighbourhood, int);
  ///@}

  ///@{
  /// TOPOLOGY: the groups holding the global maximum / minimum select them (default on).
  vtkSetMacro(KeepGlobalExtrema, bool);
  vtkGetMacro(KeepGlobalExtrema, bool);
  vtkBooleanMacro(KeepGlobalExtrema, bool);
  ///@}

  ///@{
  /// Component of the selected array (default 0).
  vtkSetClampMacro(Component, int, 0, VTK_INT_MAX);
  vtkGetMacro(Component, int);
  ///@}

  ///@{
  /// Also output every level as a vtkMultiBlockDataSet on port 1 (default off).
  vtkSetMacro(GeneratePyramid, bool);
  vtkGetMacro(GeneratePyramid, bool);
  vtkBooleanMacro(GeneratePyramid, bool);
  ///@}

  ///@{
  /// Worker threads, 0 = all hardware threads (default 0).
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// Levels computed by the last execution.
  vtkGetMacro(NumberOfLevelsComputed, int);

  /// The pyramid (output port 1).
  vtkMultiBlockDataSet* GetPyramidOutput();

protected:
  gumTopologyGuidedDownsampling();
  ~gumTopologyGuidedDownsampling() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumTopologyGuidedDownsampling(const gumTopologyGuidedDownsampling&) = delete;
  void operator=(const gumTopologyGuidedDownsampling&) = delete;

  int Method = TOPOLOGY;
  int NumberOfLevels = 1;
  int TargetSize = 0;
  int Neighbourhood = UNIFORM;
  bool KeepGlobalExtrema = true;
  int Component = 0;
  bool GeneratePyramid = false;
  int NumberOfThreads = 0;
  int NumberOfLevelsComputed = 0;
};

#endif
