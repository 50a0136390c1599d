// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumTetrahedralRayCastMapper
 * @brief Ray casting in tetrahedral meshes on the GPU (Kraus 2003 §3.3, "hardware-assisted ray
 * casting"): every pixel's ray walks from cell to cell through the face adjacency, each cell's
 * exit found from its four face planes, each segment integrated with the pre-integration table
 * and composited front to back. No visibility sort, so visibility cycles need nothing.
 *
 * The whole mesh lives in GPU buffers (97 bytes per cell: 4 face planes, 64 B; the 4 face
 * neighbours with the entry-face index packed into the low 2 bits, 16 B; the linear scalar
 * function g_t, ĝ_t of §3.3, 16 B; 1 state byte: integrate or only traverse). A frame is a
 * sequence of peels: (a) the boundary faces the rays enter through are rasterised, nearest
 * first, behind each pixel's last exit (depth peeling: a non-convex mesh, its cavities and
 * several components are re-entered), giving per pixel the entry cell and face; (b) a full
 * screen pass walks every pixel's ray from there until it leaves the mesh through a boundary
 * face, reaches the step limit or the opacity EarlyTerminationOpacity. The peels stop when no
 * ray enters again (an occlusion query) or after MaximumEntriesPerRay of them.
 *
 * Per cell: the exit is the nearest plane crossing among the faces other than the entry face
 * that the ray leaves through (n_i . r > 0); the ray parameter never decreases (ties and
 * rounding at edges and vertices cannot step backwards); a cell with no such face ends the walk
 * (counted as stuck; the ray goes on at its next boundary entry). s_f, s_b come from the cell's
 * linear function at the entry and exit points, l is the world length between them (the
 * volume's matrix included), in orthographic and perspective views alike; the segment's
 * premultiplied colour and opacity (Eq. 3.1) are integrated across the transfer function's
 * control points in the shader (EXACT, the integration gumPreIntegratedProjectedTetrahedraMapper
 * uses in its EXACT mode) or read from the 3D table C~, alpha(s_f, s_b, l) of
 * gum::BuildPreIntegrationTable (Exact3D) (TABLE).
 *
 * Cells not integrated but walked through: imaginary cells (cell array ImaginaryArrayName,
 * gumConvexify), cells whose scalar range is fully transparent (thesis §3.1.2), cells with NaN
 * / Inf scalars and flat cells.
 *
 * Progress: a frame that builds the per-cell data (the first, and the first after the input
 * or its scalars changed) reports its progress as the mapper's vtkCommand::ProgressEvent,
 * rising from 0 to 1 (GetProgress), so ParaView's progress bar moves; later frames report
 * nothing.
 *
 * Input: point scalars (SetScalarMode / SelectScalarArray, component 0), tetrahedra only; errors
 * and warnings as gumPreIntegratedProjectedTetrahedraMapper's, plus an error when the mesh does
 * not fit the GPU's buffer textures. Rays stop at the scene's opaque geometry (its depth
 * buffer); a perspective camera inside the mesh starts every ray in the eye's cell (located on
 * the CPU); where the near plane cuts the mesh otherwise (an orthographic camera inside it),
 * the cut's polygons are rasterised first, so each ray starts in its near-plane point's cell.
 * Isosurfaces (SetIsoValue, thesis §3.1.2): each crossing composited at its place between the
 * pieces of volume of its segment (EXACT and TABLE), as the PT mapper's EXACT mode does, flat
 * or lit (SetIsoSurfaceShading). Progressive refinement: InteractiveStepsPerRay, LODBudget.
 *
 * New() gives the OpenGL implementation (gumOpenGLTetrahedralRayCastMapper, module
 * gum::RenderingVolumeOpenGL2) through VTK's object factory; this class alone cannot draw.
 */
#ifndef gumTetrahedralRayCastMapper_h
#define gumTetrahedralRayCastMapper_h

#include "gumRenderingVolumeModule.h"

#include <vtkUnstructuredGridVolumeMapper.h>

#include <memory>
#include <string>

class vtkDataArray;
class vtkFloatArray;
class vtkRenderer;
class vtkUnstructuredGrid;
class vtkVolume;
class vtkVolumeProperty;
class vtkWindow;
struct gumRayCastFrame;

class GUMRENDERINGVOLUME_EXPORT gumTetrahedralRayCastMapper : public vtkUnstructuredGridVolumeMapper
{
public:
  static gumTetrahedralRayCastMapper* New();
  vtkTypeMacro(gumTetrahedralRayCastMapper, vtkUnstructuredGridVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How each segment (s_f, s_b, l) is integrated (IntegrationMode).
  enum
  {
    /// across the transfer function's control points in the shader (thesis §3.2, Eq. 3.1;
    /// gumLinearPieceIntegralFS.glsl, shared with the PT mapper's EXACT mode): exact for
    /// piecewise-linear functions whatever their features' width
    EXACT = 0,
    /// looked up in the 3D pre-integration table (TableSize^2 x LengthTableSize): fewer
    /// instructions per step, accurate to the table's resolution
    TABLE = 1
  };

  /// How the scalar opacity o(s) with unit distance u becomes the extinction tau(s) (the values
  /// of gumPreIntegratedProjectedTetrahedraMapper::OpacityMappings).
  enum OpacityMappings
  {
    TRANSMITTANCE = 0,     ///< tau = -ln(1 - o) / u (VTK's ray casters of image data)
    LINEAR_ATTENUATION = 1 ///< tau = o / u (VTK's unstructured-grid mappers; default)
  };
  ///@{
  /// One of OpacityMappings (default LINEAR_ATTENUATION; see gumTransferFunctionAdapter).
  vtkSetClampMacro(OpacityMapping, int, TRANSMITTANCE, LINEAR_ATTENUATION);
  vtkGetMacro(OpacityMapping, int);
  void SetOpacityMappingToTransmittance() { this->SetOpacityMapping(TRANSMITTANCE); }
  void SetOpacityMappingToLinearAttenuation() { this->SetOpacityMapping(LINEAR_ATTENUATION); }
  ///@}

  ///@{
  /// EXACT (default) or TABLE.
  vtkSetClampMacro(IntegrationMode, int, EXACT, TABLE);
  vtkGetMacro(IntegrationMode, int);
  ///@}

  ///@{
  /// TABLE: table nodes per scalar axis (s_f, s_b); [2, 1024], default 128.
  vtkSetClampMacro(TableSize, int, 2, 1024);
  vtkGetMacro(TableSize, int);
  /// TABLE: table nodes along l; [2, 1024], default 64.
  vtkSetClampMacro(LengthTableSize, int, 2, 1024);
  vtkGetMacro(LengthTableSize, int);
  ///@}

  ///@{
  /// A ray stops once its opacity reaches this; (0, 1], default 0.998 (what is left behind
  /// adds at most 0.002 = 0.51/255 to a pixel). 1 = never before the end of the mesh.
  vtkSetClampMacro(EarlyTerminationOpacity, double, 1e-3, 1.0);
  vtkGetMacro(EarlyTerminationOpacity, double);
  /// Cells a ray may visit (all its walks together); [1, 2^30], default 1,000,000. Rays that
  /// reach it are stopped and counted (GetLastTruncatedRays).
  vtkSetClampMacro(MaximumStepsPerRay, int, 1, 1 << 30);
  vtkGetMacro(MaximumStepsPerRay, int);
  /// Boundary entries per ray (peels); [1, 4096], default 256. Rays with more entries lose the
  /// rest (counted in GetLastPeels == MaximumEntriesPerRay).
  vtkSetClampMacro(MaximumEntriesPerRay, int, 1, 4096);
  vtkGetMacro(MaximumEntriesPerRay, int);
  ///@}

  ///@{
  /**
   * Progressive refinement (thesis §3.3, step 4: a bounded number of steps per frame,
   * completed when still). 0 (default): off, every frame is complete. N > 0: in a *moving*
   * frame (the camera, the volume, its property, this mapper's settings, the data or the
   * viewport changed since the last frame) every ray walks at most N cells and pauses there:
   * a partial image at a bounded cost. The next *still* frame (nothing changed) goes on from
   * the paused rays to the complete image, the same as without the budget to float rounding;
   * a still frame after a complete one reuses its image. Off where the scene has opaque
   * geometry (its depth may change unseen). GetLastFrameKind, GetLastPausedRays,
   * GetLastFrameComplete report it.
   */
  vtkSetClampMacro(InteractiveStepsPerRay, int, 0, 1 << 30);
  vtkGetMacro(InteractiveStepsPerRay, int);
  /**
   * The same as a frame-time budget in ms while the camera moves (the PT mapper's property);
   * 0 (default) = off. The steps per ray of a moving frame follow from it and the processor
   * rate of the last full or partial frame (its draw time over its rays x steps; needs
   * ComputeStatistics): N = budget / (seconds per step x rays), at least 1; with
   * InteractiveStepsPerRay too, the smaller. The first frame (nothing measured) is full.
   * GetLastStepBudget: the N of the last frame (0: none).
   */
  vtkSetClampMacro(LODBudget, double, 0.0, 1e6);
  vtkGetMacro(LODBudget, double);
  vtkGetMacro(LastStepBudget, int);
  /// What the last frame was (GetLastFrameKind).
  enum FrameKinds
  {
    FRAME_FULL = 0,      ///< rendered completely
    FRAME_PARTIAL = 1,   ///< moving, with the step budget: rays paused
    FRAME_COMPLETED = 2, ///< still: the paused rays of the last frame went on to the end
    FRAME_REUSED = 3     ///< still after a complete frame: its image again
  };
  vtkGetMacro(LastFrameKind, int);
  vtkGetMacro(LastPausedRays, vtkIdType); ///< rays paused by the budget (ComputeStatistics)
  /// The image is complete (false after a partial frame that paused rays, or may have).
  vtkGetMacro(LastFrameComplete, bool);
  ///@}

  ///@{
  /// Empty-space skipping (default on): cells whose scalar range the transfer function maps to
  /// zero extinction (gum::ComputeTransparentCells, exact for piecewise-linear functions) are
  /// walked through without reading their function or integrating (counted in
  /// GetLastSkippedSteps). Off: they are integrated (to nothing) like every other cell.
  vtkSetMacro(SkipTransparentCells, bool);
  vtkGetMacro(SkipTransparentCells, bool);
  vtkBooleanMacro(SkipTransparentCells, bool);
  /**
   * Jump over the cells not integrated instead of walking them (default off): the entry passes
   * rasterise the faces of the region of cells that are integrated (or hold an isovalue)
   * where it borders the outside or a cell not integrated, so a ray ends its walk where it
   * would enter a transparent (or imaginary, NaN, flat) cell and the next peel takes its next
   * entry into the region behind: no step through transparent space, at the cost of one
   * boundary pass per region a ray crosses (more peels). Rebuilt on the CPU when the state
   * bytes change (a transfer-function edit).
   */
  vtkSetMacro(JumpTransparentCells, bool);
  vtkGetMacro(JumpTransparentCells, bool);
  vtkBooleanMacro(JumpTransparentCells, bool);
  ///@}

  ///@{
  /**
   * Flat isosurfaces (thesis §3.1.2), the API of gumPreIntegratedProjectedTetrahedraMapper:
   * isovalues in scalar units (NaN / Inf ignored with a warning), any number; colours default
   * to the colour transfer function at the isovalue, the back colour (rays running down the
   * scalar) to the front colour, opacity 1. Every segment composites the isovalues it crosses
   * ((s_f, s_b] running up, [s_b, s_f) running down: each crossing once) at their places between
   * the pieces of volume, unlit. Imaginary cells show none.
   */
  void SetNumberOfIsoValues(int n);
  int GetNumberOfIsoValues();
  void SetIsoValue(int i, double value);
  double GetIsoValue(int i);
  void SetIsoColor(int i, double r, double g, double b);
  void SetIsoBackColor(int i, double r, double g, double b);
  /// Opacity of isosurface i in [0, 1] (default 1).
  void SetIsoOpacity(int i, double opacity);
  /// How the isosurfaces are shaded (the PT mapper's values FLAT and SMOOTH).
  enum IsoSurfaceShadings
  {
    FLAT = 0,  ///< each in its colour, unlit (default)
    SMOOTH = 1 ///< lit at each crossing with the interpolated vertex gradients, a headlight
  };
  /**
   * FLAT (default) or SMOOTH: each crossing lit with the per-vertex gradients (average of the
   * incident cells' gradients) interpolated there (gum::BuildVertexGradientFields: a per-cell
   * affine field, 48 more bytes per cell on the GPU) and a headlight: colour x (ambient +
   * diffuse |cos|) + specular |cos|^power, from the volume property (thesis §3.1.2), as the
   * PT mapper's SMOOTH.
   */
  vtkSetClampMacro(IsoSurfaceShading, int, FLAT, SMOOTH);
  vtkGetMacro(IsoSurfaceShading, int);
  void SetIsoSurfaceShadingToFlat() { this->SetIsoSurfaceShading(FLAT); }
  void SetIsoSurfaceShadingToSmooth() { this->SetIsoSurfaceShading(SMOOTH); }
  /// Draw the isosurfaces only (no volume). Default false: isosurfaces and volume mixed.
  vtkSetMacro(IsoSurfacesOnly, bool);
  vtkGetMacro(IsoSurfacesOnly, bool);
  vtkBooleanMacro(IsoSurfacesOnly, bool);
  ///@}

  ///@{
  /// Cell array flagging imaginary cells (nonzero), default "Imaginary": walked through, not
  /// integrated.
  vtkSetStringMacro(ImaginaryArrayName);
  vtkGetStringMacro(ImaginaryArrayName);
  ///@}

  ///@{
  /// Read the rays' counters back after each frame (GetLastSteps, ...); default on. Costs one
  /// read of a float image of the viewport's size.
  vtkSetMacro(ComputeStatistics, bool);
  vtkGetMacro(ComputeStatistics, bool);
  vtkBooleanMacro(ComputeStatistics, bool);
  ///@}

  ///@{
  /// Statistics of the last frame (the ray counters only with ComputeStatistics).
  vtkGetMacro(LastDrawTime, double);          ///< seconds of the GPU part (uploads, peels, walks)
  vtkGetMacro(LastPeels, int);                ///< entry passes drawn
  vtkGetMacro(LastRays, vtkIdType);           ///< rays that entered the mesh
  vtkGetMacro(LastSteps, double);             ///< cell visits, all rays
  vtkGetMacro(LastSkippedSteps, double);      ///< visits of cells not integrated (state 0)
  vtkGetMacro(LastTruncatedRays, vtkIdType);  ///< rays stopped by MaximumStepsPerRay
  vtkGetMacro(LastTerminatedRays, vtkIdType); ///< rays stopped by EarlyTerminationOpacity
  vtkGetMacro(LastStuckWalks, vtkIdType);     ///< walks that found no exit face
  vtkGetMacro(LastCulledCells, vtkIdType);    ///< cells with a transparent scalar range
  vtkGetMacro(LastIsoCells, vtkIdType);       ///< cells whose scalar range holds an isovalue
  /// Perspective camera inside the mesh: the cell of the eye where every ray starts; -1 none.
  vtkGetMacro(LastStartCell, vtkIdType);
  /// Cells the near plane cuts, where rays start on the near plane (orthographic views, or a
  /// perspective eye outside the mesh with the near plane inside it); 0 when it cuts none.
  vtkGetMacro(LastNearPlaneCells, vtkIdType);
  /// The rays stopped at the depth of the scene's opaque geometry (copied this frame).
  vtkGetMacro(LastFrameUsedSceneDepth, bool);
  vtkGetMacro(LastImaginaryCells, vtkIdType);
  vtkGetMacro(NumberOfGeometryUploads, int); ///< per-cell data uploads since creation
  /// Transfer-function preparations: table builds (TABLE) or control-point conversions (EXACT).
  vtkGetMacro(NumberOfTableBuilds, int);
  /// Bytes of the per-cell data on the GPU (planes, neighbours, functions, state bytes).
  vtkGetMacro(GPUBytesPerCell, int);
  ///@}

  ///@{
  /// Largest number of texels a buffer texture may have: 0 (default) = the GL's
  /// GL_MAX_TEXTURE_BUFFER_SIZE; a smaller value makes the mapper treat smaller meshes as too
  /// large (for tests of that error).
  vtkSetClampMacro(MaximumBufferTexels, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumBufferTexels, vtkIdType);
  ///@}

  ///@{
  /// Keep a float copy of the volume's own image (premultiplied RGBA over transparent black,
  /// width * height tuples, row 0 at the bottom) after each render; default off. For tests.
  vtkSetMacro(CaptureImage, bool);
  vtkGetMacro(CaptureImage, bool);
  vtkBooleanMacro(CaptureImage, bool);
  vtkFloatArray* GetCapturedImage() { return this->CapturedImage; }
  vtkGetVector2Macro(CapturedImageSize, int);
  ///@}

  /// The GL_RENDERER string of the last render ("" before the first).
  const char* GetRendererString() { return this->RendererString.c_str(); }

  /**
   * Builds ahead of the first Render what the frames of `input` need and no OpenGL context,
   * camera or transfer function (per-cell data, face adjacency by position, the per-cell
   * layout), reporting this mapper's ProgressEvent from 0 to 1; as
   * gumPreIntegratedProjectedTetrahedraMapper::PrepareData (see there: `scalars`, when a Render
   * uses them, what it reports then). Returns false after reporting why.
   */
  bool PrepareData(vtkUnstructuredGrid* input, vtkDataArray* scalars = nullptr);
  /// Per-cell data built from an input since creation (by PrepareData or a Render).
  int GetNumberOfDataBuilds();

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  gumTetrahedralRayCastMapper();
  ~gumTetrahedralRayCastMapper() override;

  /// The device-free part of a frame: checks the input, rebuilds what changed (per-cell GPU
  /// layout, boundary faces, table, state bytes) and fills this->Frame. Returns false when there
  /// is nothing to draw (after reporting why).
  bool PrepareFrame(vtkRenderer* ren, vtkVolume* vol);
  ///@{
  /// The steps of PrepareFrame (after the shared input checks; the camera between geometry and
  /// tables): each false after reporting why.
  /// The per-cell data, when the input changed, with progress at `progressScale` times the
  /// frame's (1 in a frame; PrepareData maps the data stages onto [0, 1]).
  bool PrepareGeometry(
    vtkUnstructuredGrid* grid, vtkDataArray* scalars, double progressScale = 1.0);
  bool PrepareTables(vtkVolumeProperty* property);
  bool PrepareState(vtkUnstructuredGrid* grid);
  bool PrepareGradients(vtkVolumeProperty* property, vtkDataArray* scalars);
  void LocateEye();
  void CutNearPlane(vtkRenderer* ren);
  ///@}

  /// The progress of a frame that rebuilds the per-cell data (gumVolumeRenderFrame::
  /// ReportsProgress), at the end of each stage: per-cell data, adjacency (by position), GPU
  /// layout, table, the device's uploads, then 1 after the draw.
  static constexpr double PROGRESS_GEOMETRY = 0.35;
  static constexpr double PROGRESS_ADJACENCY = 0.65;
  static constexpr double PROGRESS_LAYOUT = 0.75;
  static constexpr double PROGRESS_TABLES = 0.8;
  static constexpr double PROGRESS_UPLOADED = 0.95;

  int IntegrationMode = EXACT;
  int OpacityMapping = LINEAR_ATTENUATION;
  int TableSize = 128;
  int LengthTableSize = 64;
  double EarlyTerminationOpacity = 0.998;
  int MaximumStepsPerRay = 1000000;
  int MaximumEntriesPerRay = 256;
  char* ImaginaryArrayName = nullptr;
  bool ComputeStatistics = true;
  bool IsoSurfacesOnly = false;
  int IsoSurfaceShading = FLAT;
  int InteractiveStepsPerRay = 0;
  double LODBudget = 0.0;
  int LastStepBudget = 0;
  int LastFrameKind = FRAME_FULL;
  vtkIdType LastPausedRays = 0;
  bool LastFrameComplete = true;
  vtkIdType MaximumBufferTexels = 0;

  double LastDrawTime = 0.0;
  int LastPeels = 0;
  vtkIdType LastRays = 0;
  double LastSteps = 0.0;
  double LastSkippedSteps = 0.0;
  bool SkipTransparentCells = true;
  bool JumpTransparentCells = false;
  vtkIdType LastTruncatedRays = 0;
  vtkIdType LastTerminatedRays = 0;
  vtkIdType LastStuckWalks = 0;
  vtkIdType LastCulledCells = 0;
  vtkIdType LastIsoCells = 0;
  vtkIdType LastStartCell = -1;
  vtkIdType LastNearPlaneCells = 0;
  bool LastFrameUsedSceneDepth = false;
  vtkIdType LastImaginaryCells = 0;
  int NumberOfGeometryUploads = 0;
  int NumberOfTableBuilds = 0;
  int GPUBytesPerCell = 97;
  bool CaptureImage = false;
  vtkFloatArray* CapturedImage = nullptr;
  int CapturedImageSize[2] = { 0, 0 };
  std::string RendererString;

  std::unique_ptr<gumRayCastFrame> Frame;

private:
  gumTetrahedralRayCastMapper(const gumTetrahedralRayCastMapper&) = delete;
  void operator=(const gumTetrahedralRayCastMapper&) = delete;
};

#endif
