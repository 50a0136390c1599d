// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumPreIntegratedProjectedTetrahedraMapper
 * @brief Pre-integrated projected tetrahedra for tetrahedral vtkUnstructuredGrids: as fast as
 * cell projection, as accurate as ray integration (Kraus 2003, thesis §3.1,
 * §3.3, §4.4).
 *
 * Every visible tetrahedron is drawn as its front faces, back to front in the order of gum's
 * visibility sort (gum::VisibilitySorter: MPVOC, with occlusion constraints on non-convex
 * meshes); the pre-integrated colour and opacity of the segment each pixel's ray cuts out of
 * the cell are composited (premultiplied, Eq. 2.6 / 3.1) in a float framebuffer, which is then
 * blended over the scene.
 *
 * Modes:
 *  - EXACT (default): each fragment computes its own ray (orthographic or perspective), its exit
 *    from the cell by ray-plane intersection with the cell's face planes (thesis §3.3), and s_f,
 *    s_b and l exactly from the cell's linear scalar function; the segment is cut at the
 *    transfer function's control points and at the isovalues inside [s_f, s_b], every piece
 *    integrated in closed form (linear colour and extinction, Eq. 3.1, cancellation-free,
 *    gum::linear) and composited front to back with the isosurfaces at their places: exact for
 *    any feature width, with no table (at most MAXIMUM_CONTROL_POINTS control points);
 *  - THESIS_PT: Shirley-Tuchman classification and decomposition of each projected cell
 *    (computed on the CPU each frame) with (s_f, s_b, l) at the thick vertex, interpolated
 *    linearly in screen space, and the same 3D table (thesis §3.1, Fig. 3.2);
 *  - FAST_2D: exact s_f, s_b, l per fragment, but the 2D table at the average cell thickness
 *    l_bar, linear in l (Eq. 3.2, with the parenthesis of the printed blend result corrected to
 *    (1 - (l / l_bar) alpha) C~, and clamping).
 *    With isovalues set, FAST_2D renders as EXACT does (the exact mix of thesis §3.1.2 has no
 *    2D form).
 *  THESIS_PT and FAST_2D tabulate with nodes where the transfer function changes and lengths
 *  even in optical depth (AdaptTableAxes, default on; FAST_2D then scales the l_bar entry by
 *  alpha(l) / alpha(l_bar) with alpha exact, Eq. 3.2 for thin cells) and report the table's
 *  estimated error (GetLastTableMaximumError, GetLastTableRMSError).
 *
 * Isosurfaces (SetNumberOfIsoValues / SetIsoValue): flat-shaded, any number at the same cost
 * (or smoothly shaded with vertex gradients, SetIsoSurfaceShading),
 * from a pre-integrated isosurface table (thesis §3.1.2, Fig. 3.6) with two-sided colours
 * (SetIsoColor / SetIsoBackColor) and opacities; mixed with the volume exactly unless
 * IsoSurfacesOnly: EXACT composites each crossing between the pieces of volume (FLAT, SMOOTH) or
 * stops the volume at the first crossing (TABLE, more than 16 isovalues; thesis §3.1.2);
 * THESIS_PT uses the iso-stopped volume table.
 *
 * Cyclic clusters of the sort (MPVOC / MPVONCC) are composited with Eq. 4.1 (attenuate, then
 * add each cell attenuated by the cells in front of it; thesis §4.4) in an extra float buffer,
 * so visibility cycles render correctly. Cells flagged in the cell array ImaginaryArrayName
 * (convexified meshes, gumConvexify) are sorted but never drawn.
 *
 * What the scene does not need is skipped: cells whose scalar range is fully transparent (and
 * contains no isovalue) are culled before sorting and drawing; the tables are rebuilt only when
 * the transfer function (the volume property's MTime), the table sizes, the isovalues or the
 * scalar range change; the sort is reused while the viewpoint and the data are unchanged; the
 * geometry is uploaded once per data change and only the order (4 bytes per cell) when it
 * changed. With LODBudget > 0 (ms) a frame predicted to take longer than the budget is drawn at
 * a reduced resolution while the camera moves and refined to full resolution when it stops.
 *
 * Progress: a frame that builds the per-cell data (the first, and the first after the input
 * or its scalars changed: adjacency, cell data, tables, first sort, upload; seconds at millions
 * of cells) reports its progress as the mapper's vtkCommand::ProgressEvent, rising from 0 to 1
 * (GetProgress), so ParaView's progress bar moves; frames that only sort again report nothing.
 *
 * Input: point scalars (SetScalarMode / SelectScalarArray, component 0), tetrahedra only. Bad
 * input gets a vtkErrorMacro (no scalars, cell scalars only, non-tetrahedral cells) or a warning
 * (empty mesh, NaN scalars: those cells are not drawn, zero-size viewport) and draws nothing.
 *
 * Lengths are world lengths: the volume's matrix (any affine one) is taken into account; the
 * scalar opacity unit distance u of the property is in world units. The scalar opacity o becomes
 * the extinction tau = o / u (OpacityMapping LINEAR_ATTENUATION, the default: the volume
 * ParaView's Volume representation shows for the same colour map) or -ln(1 - o) / u
 * (TRANSMITTANCE); see gumTransferFunctionAdapter.
 *
 * New() gives the OpenGL implementation (gumOpenGLPreIntegratedProjectedTetrahedraMapper,
 * module gum::RenderingVolumeOpenGL2) through VTK's object factory; this class alone cannot
 * draw.
 */
#ifndef gumPreIntegratedProjectedTetrahedraMapper_h
#define gumPreIntegratedProjectedTetrahedraMapper_h

#include "gumRenderingVolumeModule.h"

#include <vtkUnstructuredGridVolumeMapper.h>

#include <memory>
#include <string>

class vtkFloatArray;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;
class vtkDataArray;
class vtkUnstructuredGrid;
class vtkWindow;
class gumProjectedTetrahedraFrame;

class GUMRENDERINGVOLUME_EXPORT gumPreIntegratedProjectedTetrahedraMapper
  : public vtkUnstructuredGridVolumeMapper
{
public:
  static gumPreIntegratedProjectedTetrahedraMapper* New();
  vtkTypeMacro(gumPreIntegratedProjectedTetrahedraMapper, vtkUnstructuredGridVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    EXACT = 0,
    THESIS_PT = 1,
    FAST_2D = 2
  };

  ///@{
  /// EXACT (default), THESIS_PT or FAST_2D (see the class documentation).
  vtkSetClampMacro(Mode, int, EXACT, FAST_2D);
  vtkGetMacro(Mode, int);
  void SetModeToExact() { this->SetMode(EXACT); }
  void SetModeToThesisPT() { this->SetMode(THESIS_PT); }
  void SetModeToFast2D() { this->SetMode(FAST_2D); }
  /// "Exact", "ThesisPT" or "Fast2D".
  const char* GetModeAsString();
  ///@}

  /// How the scalar opacity o(s) with unit distance u becomes the extinction tau(s) (the values
  /// of gumReferenceRenderer::OpacityMappings).
  enum OpacityMappings
  {
    /// tau = -ln(1 - o) / u: o is the opacity of a slab of thickness u (VTK's ray casters of
    /// image data).
    TRANSMITTANCE = 0,
    /// tau = o / u: o is an attenuation coefficient per unit distance, as in VTK's
    /// unstructured-grid mappers (ParaView's Volume representation). Default.
    LINEAR_ATTENUATION = 1
  };
  ///@{
  /// One of OpacityMappings (default LINEAR_ATTENUATION); every mode and the isosurfaces follow
  /// it (a change rebuilds the tables).
  vtkSetClampMacro(OpacityMapping, int, TRANSMITTANCE, LINEAR_ATTENUATION);
  vtkGetMacro(OpacityMapping, int);
  void SetOpacityMappingToTransmittance() { this->SetOpacityMapping(TRANSMITTANCE); }
  void SetOpacityMappingToLinearAttenuation() { this->SetOpacityMapping(LINEAR_ATTENUATION); }
  ///@}

  ///@{
  /// Table nodes per scalar axis (s_f, s_b); [2, 1024], default 128.
  vtkSetClampMacro(TableSize, int, 2, 1024);
  vtkGetMacro(TableSize, int);
  /// Table nodes along l (3D tables); [2, 1024], default 64.
  vtkSetClampMacro(LengthTableSize, int, 2, 1024);
  vtkGetMacro(LengthTableSize, int);
  ///@}

  ///@{
  /**
   * THESIS_PT and FAST_2D without isovalues (default on): the volume table's nodes where the
   * transfer function changes (every control point a node, the rest graded by its variation)
   * and lengths even in optical depth, so a feature narrower than a uniform table cell is not
   * lost and opaque cells are exact in opacity (gum::ScalarAxis::TransferFunction,
   * gum::LengthAxis::OpticalDepth; Documentation/algorithms/pre-integration.md). Off: the
   * uniform axes of thesis §3.1.
   */
  vtkSetMacro(AdaptTableAxes, bool);
  vtkGetMacro(AdaptTableAxes, bool);
  vtkBooleanMacro(AdaptTableAxes, bool);
  ///@}

  ///@{
  /// Isovalues (scalar units). Colours default to the colour transfer function at the
  /// isovalue on both sides, opacity 1 (opaque).
  void SetNumberOfIsoValues(int n);
  int GetNumberOfIsoValues();
  void SetIsoValue(int i, double value);
  double GetIsoValue(int i);
  /// Colour seen by rays running up the scalar (s_f < s_b), resp. down (the back side).
  void SetIsoColor(int i, double r, double g, double b);
  void SetIsoBackColor(int i, double r, double g, double b);
  /// Opacity of isosurface i in [0, 1] (default 1).
  void SetIsoOpacity(int i, double opacity);
  enum IsoSurfaceShadings
  {
    FLAT = 0,
    SMOOTH = 1,
    TABLE = 2
  };
  /**
   * FLAT (default): each isosurface in its colour, unlit. In the EXACT and FAST_2D modes with
   * up to 16 isovalues every fragment finds the isovalues its segment crosses (exactly, so the
   * surfaces have no cracks at cell faces); otherwise as TABLE.
   * SMOOTH (EXACT and FAST_2D modes, up to 16 isovalues): the same crossings, each lit: the
   * per-vertex gradients (average of the incident cells' gradients, thesis §3.1.2) interpolated
   * linearly to the crossing, a headlight, colour (ambient + diffuse |n.v|) + white specular
   * |n.v|^power with the coefficients of the volume property (Ambient, Diffuse, Specular,
   * SpecularPower). THESIS_PT, or more than 16 isovalues: flat from the table, with a warning.
   * TABLE: unlit, from the pre-integrated isosurface table (thesis §3.1.2): one lookup per
   * fragment for any number of isosurfaces, with faint cracks where a crossing lies near a cell
   * face (the table's linear interpolation).
   */
  vtkSetClampMacro(IsoSurfaceShading, int, FLAT, TABLE);
  vtkGetMacro(IsoSurfaceShading, int);
  void SetIsoSurfaceShadingToFlat() { this->SetIsoSurfaceShading(FLAT); }
  void SetIsoSurfaceShadingToSmooth() { this->SetIsoSurfaceShading(SMOOTH); }
  void SetIsoSurfaceShadingToTable() { this->SetIsoSurfaceShading(TABLE); }
  /// Draw the isosurfaces only (no volume). Default false: isosurfaces and volume mixed.
  vtkSetMacro(IsoSurfacesOnly, bool);
  vtkGetMacro(IsoSurfacesOnly, bool);
  vtkBooleanMacro(IsoSurfacesOnly, bool);
  ///@}

  enum SortMethods
  {
    SORT_AUTO = -1,
    SORT_MPVO_BFS = 0,
    SORT_MPVO_DFS = 1,
    SORT_MPVOC = 2,
    SORT_MPVONC = 3,
    SORT_MPVONCC = 4,
    SORT_CENTROID = 5
  };
  ///@{
  /// gum::SortMethod values, or SORT_AUTO (default): MPVOC, with gum's occlusion constraints
  /// on non-convex meshes (exact there too; see gum::VisibilitySorter).
  vtkSetClampMacro(SortMethod, int, SORT_AUTO, SORT_CENTROID);
  vtkGetMacro(SortMethod, int);
  ///@}

  ///@{
  /// Level-of-detail budget in ms while the camera moves; 0 (default) = off.
  vtkSetClampMacro(LODBudget, double, 0.0, 1e6);
  vtkGetMacro(LODBudget, double);
  ///@}

  ///@{
  /// Cell array flagging imaginary cells (nonzero), default "Imaginary": never drawn.
  vtkSetStringMacro(ImaginaryArrayName);
  vtkGetStringMacro(ImaginaryArrayName);
  ///@}

  ///@{
  /// Statistics of the last frame.
  vtkGetMacro(LastSortTime, double);     ///< seconds of the sort (0 when the order was reused)
  vtkGetMacro(LastDrawTime, double);     ///< seconds of the GPU part (uploads, draw, composite)
  vtkGetMacro(NumberOfSorts, int);       ///< sorts actually computed since creation
  vtkGetMacro(NumberOfTableBuilds, int); ///< full table builds since creation
  /// Local table updates since creation: transfer-function edits confined to a sub-range of
  /// the scalars, applied by gum::UpdatePreIntegrationTable (bit for bit a rebuild).
  vtkGetMacro(NumberOfTableUpdates, int);
  /// Entries recomputed by the last table change over all entries (1 after a build).
  vtkGetMacro(LastTableUpdateFraction, double);
  vtkGetMacro(LastDrawnCells, vtkIdType);
  vtkGetMacro(LastCulledCells, vtkIdType);   ///< fully transparent cells skipped
  vtkGetMacro(LastClusters, vtkIdType);      ///< cyclic clusters composited by Eq. 4.1
  vtkGetMacro(NumberOfGeometryUploads, int); ///< per-cell data uploads since creation
  vtkGetMacro(LastLODFactor, int);           ///< 1: full resolution; k: 1/k of it in x and y
  /**
   * THESIS_PT and FAST_2D without isovalues: the volume table's estimated error against the
   * exact integral (gum::EstimateTableError: 4096 random segments up to the longest cell edge,
   * half of their scalars in the transfer function's intervals), largest and RMS over RGBA, in
   * units of 1/255; -1 when not estimated (EXACT, isovalues, AdaptTableAxes off).
   */
  vtkGetMacro(LastTableMaximumError, double);
  vtkGetMacro(LastTableRMSError, double);
  /// Control points (breakpoints of colour and extinction) the volume property became, and how
  /// many of them the conversion added to VTK's nodes to follow curved intervals (colour spaces
  /// other than RGB, midpoints, sharpness, the transmittance logarithm; within 1e-4, see
  /// gumTransferFunctionAdapter); updated when the property is converted.
  vtkGetMacro(LastNumberOfControlPoints, int);
  vtkGetMacro(LastNumberOfAddedControlPoints, int);
  ///@}

  /// What the mapper holds, by category (GetMemoryInBytes; the bytes per tet of each are
  /// measured in Documentation/algorithms/projected-tetrahedra.md). Host memory first, then GPU
  /// memory (on Mesa llvmpipe the GPU's memory is this process's memory too).
  enum MemoryCategories
  {
    /// host: the mesh model (gum::TetMesh's tables: adjacency with faces paired by position,
    /// boundary list; the converted copies of the adapter, none for float / double points
    /// and 64-bit cell arrays)
    MEMORY_MESH_MODEL = 0,
    /// host: the per-cell data of projection (gum::ProjectedTetrahedraGeometry: points with
    /// their scalar, triangles, face planes, linear functions) and the smooth isosurfaces'
    /// gradient fields; after the upload (EXACT, FAST_2D) only the functions and valid flags
    MEMORY_CELL_DATA = 1,
    /// host: the visibility sorter's tables (phase I, per-view work, its result), the order
    /// and clusters handed to the device, the cull and imaginary flags
    MEMORY_SORT = 2,
    /// host: the pre-integration tables (none in EXACT mode without isovalues)
    MEMORY_TABLES = 3,
    /// host: copies the device implementation keeps between frames (THESIS_PT's projected
    /// vertices)
    MEMORY_DEVICE_HOST_COPIES = 4,
    /// GPU: per-point and per-cell buffers (points, corners, planes, functions, gradients),
    /// the order and the index buffer
    MEMORY_GPU_CELL_DATA = 5,
    /// GPU: tables, control points, table knots, isovalues
    MEMORY_GPU_TABLES = 6,
    /// GPU: the float images (per pixel, not per cell)
    MEMORY_GPU_IMAGES = 7,
    NUMBER_OF_MEMORY_CATEGORIES = 8
  };
  /// Bytes held in `category` (MemoryCategories) after the last render; 0 for an unknown one.
  vtkIdType GetMemoryInBytes(int category);
  /// The name of a category ("mesh model", ...; "" for an unknown one).
  static const char* GetMemoryCategoryName(int category);
  /// The sums of the host (MEMORY_MESH_MODEL .. MEMORY_DEVICE_HOST_COPIES) and GPU categories.
  vtkIdType GetHostMemoryInBytes();
  vtkIdType GetGPUMemoryInBytes();

  /// The most control points EXACT integrates across (3 x 21845 texels fit the smallest buffer
  /// texture OpenGL 3.1 allows); beyond it EXACT reports an error and draws nothing. FAST_2D
  /// takes any number; THESIS_PT (and any mode's 3D table with isovalues) at most
  /// MAXIMUM_TABLE_WORK / (TableSize^2 x LengthTableSize), at least 64: 4096 at the default
  /// 128 x 128 x 64, whose table then takes about 8 s (each entry integrates across the points
  /// it crosses: about 1.9 ns per entry and point; issue 14: 100 k points took minutes). Beyond
  /// it the table is not built: an error, nothing drawn.
  enum
  {
    MAXIMUM_CONTROL_POINTS = 21845
  };
  static constexpr double MAXIMUM_TABLE_WORK = 4096.0 * 128.0 * 128.0 * 64.0;

  ///@{
  /// Keep a float copy of the volume's own image (premultiplied RGBA over transparent black,
  /// width * height tuples, row 0 at the bottom) after each render; default off. For tests.
  vtkSetMacro(CaptureImage, bool);
  vtkGetMacro(CaptureImage, bool);
  vtkBooleanMacro(CaptureImage, bool);
  vtkFloatArray* GetCapturedImage();
  vtkGetVector2Macro(CapturedImageSize, int);
  ///@}

  /// The GL_RENDERER string of the last render ("" before the first).
  const char* GetRendererString() { return this->RendererString.c_str(); }

  ///@{
  /// The table's scalar range and longest tabulated length (world units) of the last render
  /// (for tests that rebuild the same table).
  vtkGetVector2Macro(TableRange, double);
  vtkGetMacro(TableLength, double);
  ///@}

  /**
   * Builds ahead of the first Render what the frames of `input` need and no OpenGL context,
   * camera or transfer function: the mesh model with its face adjacency (faces paired by
   * position), the per-cell data of projection and the visibility sort's phase I (the seconds
   * of a first frame at millions of cells). Reports its progress as this mapper's ProgressEvent
   * from 0 to 1. `scalars`: the point scalars to render (one tuple per point of `input`; null:
   * the mapper's scalar selection, as Render takes it). A later Render whose input has the same
   * contents (the same vtkPoints, vtkCellArray, cell types and scalars, unmodified, e.g. a
   * shallow copy of `input`) uses them: its own progress then covers the tables, the first sort
   * and the upload. Without PrepareData the first Render builds them. Nothing is done, and no
   * progress reported, when they are built for these contents already. A representation calls
   * it in its RequestData, where ParaView shows an algorithm's progress (gum Volume does).
   * Returns false after reporting why (the checks of Render).
   */
  bool PrepareData(vtkUnstructuredGrid* input, vtkDataArray* scalars = nullptr);
  /// Per-cell data built from an input since creation (by PrepareData or a Render).
  int GetNumberOfDataBuilds();

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  gumPreIntegratedProjectedTetrahedraMapper();
  ~gumPreIntegratedProjectedTetrahedraMapper() override;

  /**
   * The device-free part of a frame: checks the input, rebuilds what changed (per-cell data,
   * tables, cull, sort) and fills this->Frame. Returns false when there is nothing to draw
   * (after reporting why).
   */
  bool PrepareFrame(vtkRenderer* ren, vtkVolume* vol);

  ///@{
  /// The steps of PrepareFrame, in this order; each returns false after reporting why.
  /// The input: a vtkUnstructuredGrid with point scalars, a renderer with a non-empty viewport.
  bool CheckInput(
    vtkRenderer* ren, vtkVolume* vol, vtkUnstructuredGrid*& grid, vtkDataArray*& scalars);
  /// When the input changed: the mesh model, the sort's phase I (progress 0 to half of
  /// `geometryEnd`), then the per-cell data (gum::BuildProjectedTetrahedraGeometry, to
  /// `geometryEnd`: PROGRESS_GEOMETRY in a frame, 1 in PrepareData). In this order the phase's
  /// transient tables are freed before the per-cell host data exist (the first frame's peak).
  bool PrepareGeometry(
    vtkUnstructuredGrid* grid, vtkDataArray* scalars, double geometryEnd = PROGRESS_GEOMETRY);
  /// The tables of `property` for the frame's geometry through its
  /// gumTransferFunctionTableCache, with the statistics.
  bool PrepareTables(vtkVolumeProperty* property);
  /// Isosurfaces crossed per fragment (FLAT, SMOOTH); the gradient fields for SMOOTH.
  bool PrepareIsosurfaces(vtkVolumeProperty* property, vtkDataArray* scalars);
  /// Fully transparent cells culled, imaginary flags, both handed to the sorter.
  bool PrepareCull(vtkUnstructuredGrid* grid);
  /// The visibility sort from the eye and focal point in the data's coordinates; false when
  /// nothing is left to draw.
  bool PrepareSort(const double eye[3], const double focal[3]);
  ///@}

  /// Frees the per-cell points, triangles and planes once the device holds them (the
  /// functions and valid flags stay for the cull and the gradient fields).
  void ReleaseHostGeometry();
  /// Rebuilds them from the mesh model and the frame's scalars (the same data: the version
  /// stays, nothing is sorted again) when the device needs them again: an upload to a new
  /// context, THESIS_PT's per-frame decomposition. No-op unless released; false on failure.
  bool RestoreHostGeometry();

  /// The progress of a frame that rebuilds the per-cell data (gumVolumeRenderFrame::
  /// ReportsProgress), at the end of each stage: per-cell data, tables, sort, the device's
  /// uploads, then 1 after the draw.
  static constexpr double PROGRESS_GEOMETRY = 0.3;
  static constexpr double PROGRESS_TABLES = 0.4;
  static constexpr double PROGRESS_SORTED = 0.85;
  static constexpr double PROGRESS_UPLOADED = 0.95;

  int Mode = EXACT;
  int OpacityMapping = LINEAR_ATTENUATION;
  int TableSize = 128;
  int LengthTableSize = 64;
  bool AdaptTableAxes = true;
  bool IsoSurfacesOnly = false;
  int IsoSurfaceShading = FLAT;
  int SortMethod = SORT_AUTO;
  double LODBudget = 0.0;
  char* ImaginaryArrayName = nullptr;

  double LastSortTime = 0.0;
  double LastDrawTime = 0.0;
  int NumberOfSorts = 0;
  int NumberOfTableBuilds = 0;
  int NumberOfTableUpdates = 0;
  double LastTableUpdateFraction = 0.0;
  vtkIdType LastDrawnCells = 0;
  vtkIdType LastCulledCells = 0;
  vtkIdType LastClusters = 0;
  int NumberOfGeometryUploads = 0;
  int LastLODFactor = 1;
  double LastTableMaximumError = -1.0;
  double LastTableRMSError = -1.0;
  int LastNumberOfControlPoints = 0;
  int LastNumberOfAddedControlPoints = 0;
  bool CaptureImage = false;
  vtkFloatArray* CapturedImage = nullptr;
  int CapturedImageSize[2] = { 0, 0 };
  std::string RendererString;
  double TableRange[2] = { 0.0, 1.0 };
  double TableLength = 1.0;

  std::unique_ptr<gumProjectedTetrahedraFrame> Frame;
  /// Bytes the device implementation holds: MEMORY_DEVICE_HOST_COPIES and the GPU categories
  /// (index category - MEMORY_DEVICE_HOST_COPIES), set after each render.
  vtkIdType DeviceMemory[4] = { 0, 0, 0, 0 };

private:
  gumPreIntegratedProjectedTetrahedraMapper(
    const gumPreIntegratedProjectedTetrahedraMapper&) = delete;
  void operator=(const gumPreIntegratedProjectedTetrahedraMapper&) = delete;
};

#endif
