// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumPreIntegrationTable
 * @brief A pre-integration table (colour and opacity of a segment with linear scalar, looked up
 * by front scalar, back scalar and length) built from a vtkVolumeProperty and a scalar range,
 * cached, and updated locally when the transfer function changes on a sub-range.
 *
 * Inputs: SetVolumeProperty (colour transfer function, scalar opacity and unit distance of
 * component Component, converted by gumTransferFunctionAdapter with OpacityMapping) and
 * SetScalarRange (the scalars the table covers; table node i of N is at
 * range[0] + i (range[1] - range[0]) / (N - 1)).
 *
 * Methods (SetMethod; thesis §2.5, §3.1, Eqs. 2.10-2.12, 3.1, 3.2; details in gum's
 * PreIntegrationTable.h and Documentation/algorithms/pre-integration.md):
 *  - EXACT_3D: C~, alpha (s_f, s_b, l), ScalarResolution^2 x LengthResolution, lengths
 *    0 .. Length (the largest segment, e.g. the largest cell diameter);
 *  - EXACT_2D: the same at the constant length Length;
 *  - LINEAR_LENGTH_2D: the exact table at l_bar = Length (average cell thickness, see
 *    ComputeAverageCellThickness), linear in l, clamped (Eq. 3.2);
 *  - INTEGRAL_FUNCTIONS / INTEGRAL_FUNCTIONS_ATTENUATED: mean extinction and emission from the
 *    integral functions T, K^tau (Eqs. 2.10-2.12), any length at lookup;
 *  - ISOSURFACES: flat isosurfaces (AddIsosurface), two-sided colours, correct ordering;
 *  - ISO_STOPPED_VOLUME: EXACT_3D with integration halted at the first isovalue.
 *
 * Update() builds the table when a parameter of this object changed since the last build and
 * otherwise, when only the property changed (its MTime, which includes its transfer functions),
 * updates it: with LocalUpdates on (default) only the entries whose [s_f, s_b] meets the
 * changed scalar range are recomputed (bit-for-bit equal to a rebuild); an unchanged transfer
 * function costs nothing. Errors (no property, empty range, bad parameters) are reported with
 * vtkErrorMacro and Update() returns false with an empty table.
 *
 * Output: GetTable() (vtkFloatArray, 4 components RGBA, tuple (i + N (j + N k)) for front node
 * i, back node j, length slice k; associated colour and alpha, or for the integral-function
 * methods mean emission and mean extinction) and GetTableImage() (the same array as point data
 * "gumPreIntegration" of a vtkImageData of N x N x slices points, spacing in scalar and length
 * units). Lookup() / Integrate() evaluate one segment through the table / exactly.
 *
 * @sa gum::PreIntegrationTable, gum::IntegrateSegment, gumTransferFunctionAdapter
 */
#ifndef gumPreIntegrationTable_h
#define gumPreIntegrationTable_h

#include "gumRenderingVolumeModule.h"

#include <vtkObject.h>
#include <vtkSmartPointer.h>
#include <vtkTimeStamp.h>

#include <memory>

class vtkDataSet;
class vtkFloatArray;
class vtkImageData;
class vtkVolumeProperty;

class GUMRENDERINGVOLUME_EXPORT gumPreIntegrationTable : public vtkObject
{
public:
  static gumPreIntegrationTable* New();
  vtkTypeMacro(gumPreIntegrationTable, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    EXACT_3D = 0,
    EXACT_2D,
    LINEAR_LENGTH_2D,
    INTEGRAL_FUNCTIONS,
    INTEGRAL_FUNCTIONS_ATTENUATED,
    ISOSURFACES,
    ISO_STOPPED_VOLUME
  };
  enum OpacityMappings
  {
    TRANSMITTANCE = 0,     ///< tau = -ln(1 - o) / u (VTK's ray casters)
    LINEAR_ATTENUATION = 1 ///< tau = o / u (VTK's unstructured-grid integrators; default)
  };
  enum Interpolations
  {
    NEAREST = 0,
    LINEAR = 1
  };

  ///@{
  /// The volume property whose component Component is tabulated (required).
  void SetVolumeProperty(vtkVolumeProperty* property);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  ///@{
  /// Scalar range covered by the table (scalar units; range[0] < range[1]; default 0, 1).
  vtkSetVector2Macro(ScalarRange, double);
  vtkGetVector2Macro(ScalarRange, double);
  ///@}

  ///@{
  /// The table method (default EXACT_3D).
  vtkSetClampMacro(Method, int, EXACT_3D, ISO_STOPPED_VOLUME);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /// Scalar nodes per axis, [1, 4096], default 128.
  vtkSetClampMacro(ScalarResolution, int, 1, 4096);
  vtkGetMacro(ScalarResolution, int);
  ///@}

  ///@{
  /// Length slices of EXACT_3D and ISO_STOPPED_VOLUME, [1, 4096], default 64.
  vtkSetClampMacro(LengthResolution, int, 1, 4096);
  vtkGetMacro(LengthResolution, int);
  ///@}

  ///@{
  /// World length, > 0, default 1: largest length (3D), constant length (EXACT_2D), l_bar
  /// (LINEAR_LENGTH_2D); unused by the other methods.
  vtkSetMacro(Length, double);
  vtkGetMacro(Length, double);
  ///@}

  ///@{
  /// How VTK's opacity maps to extinction (default LINEAR_ATTENUATION, as gum's mappers; see
  /// gumTransferFunctionAdapter.h).
  vtkSetClampMacro(OpacityMapping, int, TRANSMITTANCE, LINEAR_ATTENUATION);
  vtkGetMacro(OpacityMapping, int);
  ///@}

  ///@{
  /// TRANSMITTANCE: opacities are clamped to this before -ln(1 - o); (0, 1), default 1 - 1e-6.
  vtkSetClampMacro(MaximumOpacity, double, 1e-12, 1.0 - 1e-15);
  vtkGetMacro(MaximumOpacity, double);
  ///@}

  ///@{
  /// Component of the property, [0, 3], default 0.
  vtkSetClampMacro(Component, int, 0, 3);
  vtkGetMacro(Component, int);
  ///@}

  ///@{
  /// Update only the affected entries when only the transfer function changed (default on).
  vtkSetMacro(LocalUpdates, bool);
  vtkGetMacro(LocalUpdates, bool);
  vtkBooleanMacro(LocalUpdates, bool);
  ///@}

  ///@{
  /// Interpolation of Lookup(), NEAREST or LINEAR (default).
  vtkSetClampMacro(Interpolation, int, NEAREST, LINEAR);
  vtkGetMacro(Interpolation, int);
  ///@}

  ///@{
  /// Isosurfaces of ISOSURFACES / ISO_STOPPED_VOLUME: value (scalar units), RGB in [0, 1] for
  /// rays running up the scalar and (two-sided form) for rays running down, opacity in [0, 1].
  void AddIsosurface(double value, double r, double g, double b, double opacity);
  void AddTwoSidedIsosurface(double value, double rUp, double gUp, double bUp, double rDown,
    double gDown, double bDown, double opacity);
  void RemoveAllIsosurfaces();
  int GetNumberOfIsosurfaces();
  ///@}

  /**
   * Builds or updates the table if needed (see the class comment).
   * @return true when a valid table exists afterwards.
   */
  bool Update();

  /// The table (valid after a successful Update; empty otherwise).
  vtkFloatArray* GetTable();
  /// The table as image data: N x N x slices points, origin (range[0], range[0], 0).
  vtkImageData* GetTableImage();

  ///@{
  /// Results of the last Update: seconds spent building or updating, bytes of the table,
  /// number of full builds, whether the last change was a local update and which fraction of
  /// the entries it recomputed (1 for a build, 0 when nothing changed).
  vtkGetMacro(BuildTime, double);
  vtkIdType GetMemorySize();
  vtkGetMacro(NumberOfBuilds, int);
  vtkGetMacro(NumberOfLocalUpdates, int);
  vtkGetMacro(LastUpdateWasLocal, bool);
  vtkGetMacro(LastUpdatedFraction, double);
  ///@}

  /// Colour (associated) and opacity of the segment (sf -> sb, length l) by table lookup; zero
  /// without a table.
  void Lookup(double sf, double sb, double length, double rgba[4]);

  /// The same segment integrated exactly (gum::IntegrateSegment) with the table's function.
  void Integrate(double sf, double sb, double length, double rgba[4]);

  /**
   * l_bar for LINEAR_LENGTH_2D: 4 sum(V) / sum(S) over the tetrahedra of `grid` (the mean chord
   * length through its cells, see gum::AverageCellThickness); other cell types are skipped.
   * 0 when there is no tetrahedron.
   */
  static double ComputeAverageCellThickness(vtkDataSet* grid);

  /// The largest cell bounding-box diagonal (what vtkUnstructuredGridPreIntegration uses as its
  /// largest length): a safe Length for EXACT_3D. 0 for no cells.
  static double ComputeMaximumCellLength(vtkDataSet* grid);

protected:
  gumPreIntegrationTable();
  ~gumPreIntegrationTable() override;

private:
  gumPreIntegrationTable(const gumPreIntegrationTable&) = delete;
  void operator=(const gumPreIntegrationTable&) = delete;

  void Clear();

  vtkVolumeProperty* VolumeProperty = nullptr;
  double ScalarRange[2] = { 0.0, 1.0 };
  int Method = EXACT_3D;
  int ScalarResolution = 128;
  int LengthResolution = 64;
  double Length = 1.0;
  int OpacityMapping = LINEAR_ATTENUATION;
  double MaximumOpacity = 1.0 - 1e-6;
  int Component = 0;
  bool LocalUpdates = true;
  int Interpolation = LINEAR;

  double BuildTime = 0.0;
  int NumberOfBuilds = 0;
  int NumberOfLocalUpdates = 0;
  bool LastUpdateWasLocal = false;
  double LastUpdatedFraction = 0.0;

  vtkTimeStamp TableTime;
  vtkSmartPointer<vtkFloatArray> Table;
  vtkSmartPointer<vtkImageData> TableImage;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
