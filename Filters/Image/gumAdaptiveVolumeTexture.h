// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumAdaptiveVolumeTexture
 * @brief Builds an adaptive volume texture (thesis §5.3) of an image and outputs what it
 * reconstructs, so a user can see what an error bound costs and where resolution went.
 *
 * The volume is split into blocks of BlockSize^3 points (neighbours share their face layer);
 * every block is stored at the coarsest level of a 2x2x2 hierarchy whose reconstruction stays
 * within ErrorBound of the full-resolution data (L∞, or L2 per block), blocks whose points are
 * all empty (EmptyRange, or zero opacity under TransparencyFunction) share one packed block,
 * shared faces are made consistent so trilinear interpolation is continuous across blocks, and
 * all blocks are packed into one 3D texture addressed through an index texture (Eqs. 5.1-5.3).
 * See gum/AdaptiveVolumeTexture.h and Documentation/algorithms/adaptive-volume-textures.md.
 *
 * Input: a vtkImageData, 3D (at least 2 points along every axis), with a point array of any
 * numeric type (SetInputArrayToProcess; default the active point scalars; Component picks the
 * component). Cell data, NaN values, an empty or 1-voxel-thick image and a block size that is not
 * 2^k + 1 in [3, 129] or larger than the volume are errors (empty output).
 *
 * Output: the input's geometry with the point array reconstructed by the texture lookup
 * (float, the input array's name), the point array "AdaptiveLevel" (int: the level of the block
 * the lookup used at the point, 0 = full resolution, -1 = the shared empty block), and in field
 * data: gumAdaptiveMemoryBytes (packed + index texture), gumFullMemoryBytes (the full texture at
 * the input's type), gumMemoryRatio, gumErrorReached (the chosen norm), gumErrorBound (absolute),
 * gumMaxError, gumRMSError, gumEmptyError, gumNumberOfBlocks, gumNumberOfEmptyBlocks,
 * gumPackedDimensions, gumIndexDimensions and gumBlocksPerLevel. Progress and abort.
 */
#ifndef gumAdaptiveVolumeTexture_h
#define gumAdaptiveVolumeTexture_h

#include "gumFiltersImageModule.h"

#include <vtkImageAlgorithm.h>
#include <vtkSmartPointer.h>

class vtkPiecewiseFunction;

class GUMFILTERSIMAGE_EXPORT gumAdaptiveVolumeTexture : public vtkImageAlgorithm
{
public:
  static gumAdaptiveVolumeTexture* New();
  vtkTypeMacro(gumAdaptiveVolumeTexture, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Norms
  {
    LINF = 0, ///< largest absolute difference over a block's points
    L2 = 1    ///< root mean square difference over a block's points
  };
  enum LevelSources
  {
    AVERAGE = 0,        ///< (1, 2, 1) / 4 filtered levels (2x2x2 averaging around each point)
    SUBSAMPLE = 1,      ///< every second point
    TOPOLOGY_GUIDED = 2 ///< gumTopologyGuidedDownsampling's rules (thesis §5.2.2)
  };

  ///@{
  /// Points per block edge, replicated face included: 2^k + 1 (3, 5, 9, 17, 33, 65, 129;
  /// default 17). Out-of-range values are kept and rejected by RequestData with an error.
  vtkSetMacro(BlockSize, int);
  vtkGetMacro(BlockSize, int);
  ///@}

  ///@{
  /// Error bound (default 0.01), a fraction of the array's range when ErrorBoundIsRelative
  /// (default on), else in scalar units.
  vtkSetClampMacro(ErrorBound, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ErrorBound, double);
  vtkSetMacro(ErrorBoundIsRelative, bool);
  vtkGetMacro(ErrorBoundIsRelative, bool);
  vtkBooleanMacro(ErrorBoundIsRelative, bool);
  ///@}

  ///@{
  /// Norm of the per-block error (default LINF).
  vtkSetClampMacro(Norm, int, LINF, L2);
  vtkGetMacro(Norm, int);
  ///@}

  ///@{
  /// Where the coarser levels come from (default AVERAGE).
  vtkSetClampMacro(LevelSource, int, AVERAGE, TOPOLOGY_GUIDED);
  vtkGetMacro(LevelSource, int);
  ///@}

  ///@{
  /// Blocks whose points all lie in EmptyRange (closed; when UseEmptyRange, default off) are
  /// empty: they share one packed block holding EmptyRange[0].
  vtkSetMacro(UseEmptyRange, bool);
  vtkGetMacro(UseEmptyRange, bool);
  vtkBooleanMacro(UseEmptyRange, bool);
  vtkSetVector2Macro(EmptyRange, double);
  vtkGetVector2Macro(EmptyRange, double);
  ///@}

  ///@{
  /// Optional opacity transfer function: points where it is 0 are empty too ("transparent under
  /// the transfer function"); the empty block then holds EmptyRange[0] when UseEmptyRange, else
  /// the smallest transparent scalar among the function's points.
  void SetTransparencyFunction(vtkPiecewiseFunction* f);
  vtkPiecewiseFunction* GetTransparencyFunction();
  ///@}

  ///@{
  /// Component of the selected array (default 0), worker threads (0 = all, default).
  vtkSetClampMacro(Component, int, 0, VTK_INT_MAX);
  vtkGetMacro(Component, int);
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// Results of the last execution (0 when it failed).
  vtkGetMacro(MemoryBytes, double);
  vtkGetMacro(FullMemoryBytes, double);
  vtkGetMacro(ErrorReached, double);

  vtkMTimeType GetMTime() override;

protected:
  gumAdaptiveVolumeTexture();
  ~gumAdaptiveVolumeTexture() override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumAdaptiveVolumeTexture(const gumAdaptiveVolumeTexture&) = delete;
  void operator=(const gumAdaptiveVolumeTexture&) = delete;

  int BlockSize = 17;
  double ErrorBound = 0.01;
  bool ErrorBoundIsRelative = true;
  int Norm = LINF;
  int LevelSource = AVERAGE;
  bool UseEmptyRange = false;
  double EmptyRange[2] = { 0.0, 0.0 };
  vtkSmartPointer<vtkPiecewiseFunction> TransparencyFunction;
  int Component = 0;
  int NumberOfThreads = 0;
  double MemoryBytes = 0.0;
  double FullMemoryBytes = 0.0;
  double ErrorReached = 0.0;
};

#endif
