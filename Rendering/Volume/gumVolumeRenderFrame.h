// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumVolumeRenderFrame
 * @brief What every gum volume mapper prepares on the CPU for its device implementation, whatever
 * its algorithm (C++ only, not wrapped): the input it was prepared for and its mesh adapter, the
 * transfer function and its tables (gumTransferFunctionTableCache), the isosurfaces, the camera
 * in the data's coordinates, and the warnings already given. Version counters tell the device
 * what changed since it last uploaded.
 *
 * A mapper derives its own frame from it for its algorithm's state (e.g.
 * gumProjectedTetrahedraFrame: per-cell geometry, cull and visibility sort).
 */
#ifndef gumVolumeRenderFrame_h
#define gumVolumeRenderFrame_h

#include "gumRenderingVolumeModule.h"

#include "gumTetMeshAdapter.h"
#include "gumTransferFunctionTableCache.h"

#include "gum/PreIntegrationTable.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCamera;
class vtkDataArray;
class vtkDataSet;
class vtkMatrix4x4;
class vtkObject;
class vtkRenderer;
class vtkUnstructuredGrid;
class vtkUnstructuredGridVolumeMapper;
class vtkVolume;
class vtkVolumeProperty;

namespace gum
{
struct ProjectedTetrahedraGeometry;
}

/**
 * The progress of one stage of a mapper's frame as the mapper's ProgressEvent
 * (vtkAlgorithm::UpdateProgress of the mapper, the stage's [0, 1] onto [begin, end]), so that
 * ParaView and other observers see a long first frame move (C++ only). Never answers "stop": a
 * frame is prepared whole.
 */
class GUMRENDERINGVOLUME_EXPORT gumFrameProgress : public gum::ProgressVisitor
{
public:
  gumFrameProgress(vtkAlgorithm* mapper, double begin, double end)
    : Mapper(mapper), Begin(begin), End(end)
  {
  }
  bool Progress(double fraction) override;

private:
  vtkAlgorithm* Mapper;
  double Begin;
  double End;
};

class GUMRENDERINGVOLUME_EXPORT gumVolumeRenderFrame
{
public:
  virtual ~gumVolumeRenderFrame() = default;

  /// Largest singular value of the 3x3 part of a row-major 4x4 matrix (power iteration on
  /// M^T M): how much the model matrix stretches lengths.
  static double SpectralNorm(const double m[16]);

  /**
   * The camera step of a frame: ModelToWorld and LengthScale from the volume's matrix, Eye,
   * Direction, Parallel in the data's coordinates shifted by `origin` (the origin of the
   * device's coordinates), CameraMoved against the previous call. The unshifted eye and focal
   * point go to `eye` and `focal` (for a sort). False with `error` for a camera whose position
   * and focal point coincide or are not finite.
   */
  bool UpdateCamera(vtkCamera* camera, vtkMatrix4x4* matrix, const double origin[3], double eye[3],
    double focal[3], std::string& error);

  /**
   * The input checks of an unstructured-grid mapper's frame, errors and warnings reported on
   * `mapper`: an input that is a vtkUnstructuredGrid with points and cells, a renderer of
   * non-zero size, a volume with a property, point scalars (the mapper's scalar selection).
   * False (after the message; warnings once) when there is nothing to draw.
   */
  bool CheckUnstructuredInput(vtkUnstructuredGridVolumeMapper* mapper, vtkRenderer* ren,
    vtkVolume* vol, vtkUnstructuredGrid*& grid, vtkDataArray*& scalars);
  /**
   * The data checks of CheckUnstructuredInput, without a renderer (a mapper's PrepareData):
   * `grid` with points and cells, and point scalars: `scalars` where given (one tuple per point
   * of `grid`), else the mapper's scalar selection. False after the message (warnings once).
   */
  bool CheckUnstructuredData(
    vtkUnstructuredGridVolumeMapper* mapper, vtkUnstructuredGrid* grid, vtkDataArray*& scalars);

  ///@{
  /**
   * The contents an unstructured mapper built its per-cell data from: the grid's vtkPoints,
   * vtkCellArray and cell types and the scalars, each by object and MTime, so that a shallow
   * copy of the grid (ParaView's delivered piece of the grid a representation prepared in its
   * RequestData) counts as the same input, while the same grid object modified (a changed
   * MTime) does not. The parts are held, so the adapter's views of them stay valid.
   */
  bool IsBuiltInput(vtkUnstructuredGrid* grid, vtkDataArray* scalars) const;
  void SetBuiltInput(vtkUnstructuredGrid* grid, vtkDataArray* scalars);
  ///@}

  /// Whether `message` is given for the first time (each warning is given once).
  bool FirstTime(const std::string& message) { return this->Reported.insert(message).second; }
  /**
   * Whether the transfer-function warning `message` of `property` (what the table cache reported
   * when it re-read the property) is to be given: once per change of the property (its object
   * and MTime) or of the message; a frame that re-reads the same property (a table setting
   * changed) does not repeat it, a changed property (Shade switched off and on, an edited
   * function) gives it again.
   */
  bool NewPropertyWarning(vtkVolumeProperty* property, const std::string& message);

  // ---- input (GeometryVersion counts its changes) -------------------------------------------
  gumTetMeshAdapter Adapter; ///< the unstructured mappers' mesh
  std::uint64_t GeometryVersion = 0;
  vtkDataSet* Input = nullptr;
  vtkMTimeType InputTime = 0;
  vtkDataArray* Scalars = nullptr;
  vtkMTimeType ScalarsTime = 0;
  std::string LastInputError;                   ///< reported once per input state
  vtkSmartPointer<vtkObjectBase> BuiltParts[4]; ///< SetBuiltInput: points, cells, types, scalars
  vtkMTimeType BuiltTimes[4] = { 0, 0, 0, 0 };
  int DataBuilds = 0; ///< inputs InputChanged found changed (the mappers' NumberOfDataBuilds)

  ///@{
  /**
   * The per-cell data step of the tetrahedral mappers (gumPreIntegratedProjectedTetrahedraMapper,
   * gumTetrahedralRayCastMapper), errors and warnings reported on `mapper`.
   * InputChanged: whether `grid` or `scalars` changed since the last call (IsBuiltInput: a
   * shallow copy of the same contents has not; DataBuilds counts the changes); then it records
   * them, clears LastInputError, steps GeometryVersion, invalidates the tables
   * and starts reporting progress on `mapper` (a rebuild takes seconds on a large mesh).
   * BuildGeometry: `geometry` of the changed input: the Adapter on `grid` with faces matched by
   * position (cells that share no points sort and are walked as their merged twin, each with
   * its own scalars), then gum::BuildProjectedTetrahedraGeometry with progress [0,
   * progressEnd]; its warning (some invalid cells) is reported; false with LastInputError set
   * and `geometry` empty.
   * CheckGeometry: false after reporting LastInputError, or (a warning, once) when no cell of
   * `geometry` can be drawn.
   * TableScalarRange: the scalar range of the tables, `geometry`'s; a range of zero width is
   * padded (a warning, once: the volume is homogeneous).
   */
  bool InputChanged(vtkAlgorithm* mapper, vtkUnstructuredGrid* grid, vtkDataArray* scalars);
  bool BuildGeometry(vtkAlgorithm* mapper, vtkUnstructuredGrid* grid, vtkDataArray* scalars,
    gum::ProjectedTetrahedraGeometry& geometry, double progressEnd);
  /// The two steps of BuildGeometry, for a mapper that builds more on the mesh model in between
  /// (the PT mapper: the sort's phase I before the per-cell data, so that the sort's transient
  /// tables and the per-cell host data are never held at once): SetMesh puts the Adapter on
  /// `grid` (faces matched by position; false with LastInputError set), BuildCellData builds
  /// `geometry` on it with progress [progressBegin, progressEnd].
  bool SetMesh(vtkUnstructuredGrid* grid);
  bool BuildCellData(vtkAlgorithm* mapper, vtkDataArray* scalars,
    gum::ProjectedTetrahedraGeometry& geometry, double progressBegin, double progressEnd);
  bool CheckGeometry(vtkAlgorithm* mapper, const gum::ProjectedTetrahedraGeometry& geometry);
  void TableScalarRange(
    vtkAlgorithm* mapper, const gum::ProjectedTetrahedraGeometry& geometry, double range[2]);
  ///@}

  // ---- transfer function and tables (Tables.GetVersion()) ----------------------------------
  gumTransferFunctionTableCache Tables; ///< Volume: Exact3D, LinearLength2D or IsoStoppedVolume
  bool VolumeIs2D = false;              ///< LinearLength2D
  bool HasVolume = true;                ///< false: isosurfaces only
  /// The last version step was a local update of the volume table (the isosurface table
  /// unchanged) that rewrote only the entries (front f, back b) with f <= UpdatedHigh and
  /// b >= UpdatedLow, or b <= UpdatedHigh and f >= UpdatedLow (node indices): a device may
  /// upload those two boxes instead of the whole table.
  bool TableUpdateIsLocal = false;
  int UpdatedLow = 0;
  int UpdatedHigh = -1;
  std::vector<gumTransferFunctionTableCache::Isosurface> IsoValues; ///< as the user set them
  ///@{
  /// The isovalue API every gum mapper exposes (SetNumberOfIsoValues, SetIsoValue, SetIsoColor,
  /// SetIsoBackColor, SetIsoOpacity), on IsoValues: each setter returns whether IsoValues changed
  /// (the mapper then calls Modified()); an index that names no isovalue is an error reported on
  /// `owner`. At most 4096 isovalues; SetIsoValue grows the list, a negative index is ignored.
  bool SetNumberOfIsoValues(int n);
  bool SetIsoValue(int i, double value);
  double GetIsoValue(int i) const;
  bool SetIsoColor(
    vtkObject* owner, const char* what, int i, double r, double g, double b, bool back);
  bool SetIsoOpacity(vtkObject* owner, int i, double opacity);
  ///@}

  // ---- isosurfaces crossed per fragment (FLAT, SMOOTH) ---------------------------------------
  bool PerFragmentIsos = false;            ///< crossings found per fragment (FLAT or SMOOTH)
  bool LightIsos = false;                  ///< ... and lit (SMOOTH; gradient fields needed)
  std::vector<gum::Isosurface> SortedIsos; ///< the tables' isosurfaces ascending
  double Lighting[4] = { 0, 1, 0, 1 };     ///< ambient, diffuse, specular, specular power
  /// The isosurfaces `ascending` as the shaders that find the crossings read them
  /// (gumIsoCrossingsFS.glsl): 12 floats (3 RGBA texels) each, (v, 0, 0, 0), (colour running up
  /// the scalar, opacity), (colour running down, opacity).
  static std::vector<float> PackIsosurfaces(const std::vector<gum::Isosurface>& ascending);
  /// SMOOTH (the tetrahedral mappers): gum::BuildVertexGradientFields (12 floats per cell), the
  /// GeometryVersion it was built for, and its changes
  std::vector<float> GradientField;
  std::uint64_t GradientGeometry = ~std::uint64_t(0);
  std::uint64_t GradientVersion = 0;
  /**
   * The gradient fields of smooth isosurface shading (thesis §3.1.2): the per-vertex gradients
   * of `scalars` on Adapter's mesh (gum::ComputeMeshProperties) as per-cell affine fields in
   * the shifted coordinates of `geometry` (gum::BuildVertexGradientFields), rebuilt only when
   * GeometryVersion changed since the last build (then GradientVersion steps). False after an
   * error reported on `owner`.
   */
  bool UpdateGradientField(
    vtkObject* owner, vtkDataArray* scalars, const gum::ProjectedTetrahedraGeometry& geometry);
  /// Lighting from the volume property's ambient, diffuse, specular and specular power.
  void SetLighting(vtkVolumeProperty* property);

  // ---- camera, in the data coordinates shifted by the device's origin ------------------------
  bool Parallel = false;
  double Eye[3] = { 0, 0, 0 };       ///< perspective eye
  double Direction[3] = { 0, 0, 1 }; ///< unit view direction
  double ModelToWorld[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  double LengthScale = 1.0; ///< largest world length of a unit data vector (bound)
  bool CameraMoved = false; ///< the viewpoint differs from the previous frame's
  double LastViewKey[7] = { 0, 0, 0, 0, 0, 0, 0 };

  std::set<std::string> Reported;       ///< warnings already given (each is given once)
  const void* WarnedProperty = nullptr; ///< NewPropertyWarning's last property (compared only)
  vtkMTimeType WarnedPropertyTime = 0;  ///< its MTime then
  std::string WarnedPropertyMessage;    ///< and the message given

  // ---- progress of a frame that rebuilds the per-cell data (the first, a data change) -------
  /// This frame reports its progress: set where the per-cell data are rebuilt.
  bool ReportsProgress = false;
  /// UpdateProgress(fraction) on `mapper` where this frame reports progress.
  void ReportProgress(vtkAlgorithm* mapper, double fraction);
  /// UpdateProgress(1) where this frame reports progress, and the frame stops reporting.
  void EndProgress(vtkAlgorithm* mapper);
  /// The per-cell data were built by the mapper's PrepareData, outside a frame: the first
  /// frame on them (tables, first sort, upload) still reports its progress, from 0.
  bool PreparedAhead = false;
  /// At a frame whose per-cell data are current: where they were PreparedAhead, this frame
  /// reports its progress (UpdateProgress(0) now), once.
  void BeginFrameAfterPrepare(vtkAlgorithm* mapper);
};

/**
 * Ends a frame's progress when it goes out of scope (gumVolumeRenderFrame::EndProgress on
 * `mapper`): a device implementation's Render that reports progress ends it at 1 however it
 * returns (C++ only).
 */
class gumEndProgressAtExit
{
public:
  gumEndProgressAtExit(gumVolumeRenderFrame& frame, vtkAlgorithm* mapper)
    : Frame(frame), Mapper(mapper)
  {
  }
  ~gumEndProgressAtExit() { this->Frame.EndProgress(this->Mapper); }
  gumEndProgressAtExit(const gumEndProgressAtExit&) = delete;
  gumEndProgressAtExit& operator=(const gumEndProgressAtExit&) = delete;

private:
  gumVolumeRenderFrame& Frame;
  vtkAlgorithm* Mapper;
};

#endif
