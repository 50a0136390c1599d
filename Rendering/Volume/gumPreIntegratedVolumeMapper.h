// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumPreIntegratedVolumeMapper
 * @brief Pre-integrated GPU ray casting of vtkImageData (Kraus 2003 §5.1, "pre-integrated
 * texture-based volume rendering"): every pixel's ray runs through the volume's bounding box,
 * takes trilinear samples of the scalar at a constant step Delta and integrates every pair of
 * consecutive samples (s_f, s_b) as a segment of length Delta along which s is linear — the
 * pre-integration of the tetrahedral mappers (thesis §2.5, Eq. 3.1) instead of VTK's one
 * classified sample per step, so narrow transfer-function features between two samples are not
 * lost.
 *
 * Modes: EXACT (default) integrates each pair exactly across the transfer function's control
 * points in the fragment shader (gumLinearPieceIntegralFS.glsl, the shader of the projected
 * tetrahedra mapper's EXACT mode: any feature width, no table) and, with ExactCells (default
 * on), integrates the trilinear field's cubic exactly inside the voxel cells whose scalar range
 * holds a control point (narrow tents on curved fields: RMS <= 0.5/255 at one voxel, see
 * Documentation/algorithms/pre-integrated-volume.md); FAST_2D looks each pair up in
 * the exact 2D pre-integration table of the constant length Delta (gum::PreIntegrationMethod::
 * Exact2D, TableSize nodes per scalar axis; thesis §2.5.2 item 1), whose resolution limits
 * narrow features; HYBRID takes FAST_2D's table for every step whose blocks hold no feature point
 * and EXACT's exact cells (below, whatever ExactCells says) where they do: the cheap path of
 * FAST_2D with the exact cells' accuracy on narrow features. The last, shorter step of a ray (to the box's exit or the opaque scene) is
 * integrated at its own length (EXACT) or by opacity correction of the table's entry (FAST_2D).
 *
 * Sampling: SampleDistanceMode AUTOMATIC (default) is what vtkOpenGLGPUVolumeRayCastMapper uses
 * at full resolution (AutoAdjustSampleDistances on, ReductionFactor 1): the smallest spacing of
 * the volume in world coordinates (spacing times the length of the volume matrix's column, per
 * axis), i.e. one voxel along the finest axis; VOXELS takes SampleDistance in voxels of that
 * axis (1 = one voxel, SetSampleDistanceToOneVoxel()); WORLD takes it in world units.
 *
 * Texture: TextureMode FULL puts the whole volume (point scalars of any type, component 0 of
 * the selected array) into one 3D texture: 8- and 16-bit integers native (R8 / R16 normalized,
 * 1 or 2 bytes per voxel, NativeTextures), all other types as R32F (4 bytes); the GPU's
 * GL_MAX_3D_TEXTURE_SIZE (or MaximumTextureSize) bounds each dimension and MaximumTextureBytes
 * the size: a larger volume falls back to an adaptive texture (AutomaticAdaptiveFallback,
 * lossless first) or, when none fits, is an error (nothing drawn). TextureMode ADAPTIVE (thesis §5.3) builds an adaptive volume texture of
 * the volume (gum::BuildAdaptiveTexture: blocks of AdaptiveBlockSize points, each at the coarsest
 * level whose reconstruction stays within AdaptiveErrorBound x the finite scalar range, L∞ or
 * per-block L2; blocks empty under AdaptiveEmptyRange or, with
 * AdaptiveEmptyFromTransferFunction, under the zero-extinction intervals of the transfer
 * function share one packed block) and uploads its RGBA32F index texture and R32F packed
 * texture; the ray samples s through gumAdaptiveTextureLookup.glsl (Eqs. 5.1-5.3, trilinear and
 * continuous across blocks; one hardware-filtered fetch, or eight fetches without
 * AdaptiveHardwareFiltering). Only a change of the data, the bound, the norm, the block size or
 * the empty settings (the transfer function's zero intervals when they define emptiness)
 * rebuilds it (NumberOfAdaptiveBuilds). The scalar error at every point outside empty blocks is
 * at most the bound (AdaptiveErrorReached), and since both fields are trilinear on every voxel
 * cell, the sampled s differs from FULL's by at most that anywhere. Empty-space skipping then
 * uses the adaptive texture's own blocks (b - 1 cells per edge, BlockSize is ignored), with each
 * block's range taken from its packed texels, so skipping stays exact for what is rendered. NaN
 * / Inf voxels are refused in ADAPTIVE (an error, nothing drawn; FULL draws them transparent).
 *
 * Skipping (thesis §5.1's empty space, §3.1.2's transparent cells): a min / max grid of blocks
 * of BlockSize cells (gum::BuildVolumeBlocks, rebuilt only when the data change) is classified
 * against the transfer function (gum::ClassifyVolumeBlocks, redone when the function changes);
 * a ray that samples a block whose whole scalar range has zero extinction jumps to the last
 * sample position inside that block: those segments add nothing, so the image is the one
 * without skipping (EmptySpaceSkipping off). FAST_2D widens each range by one table node. A ray
 * stops once its opacity reaches EarlyTerminationOpacity (default 0.998: what is left adds at
 * most 0.51/255).
 *
 * Opacity: OpacityMapping TRANSMITTANCE (default; tau = -ln(1 - o) / u, what VTK's image-data ray
 * casters do per sample) or LINEAR_ATTENUATION (tau = o / u), the names of gumReferenceRenderer.
 * Opaque geometry of the scene clips the rays through the depth buffer. NaN / Inf voxels: the
 * segments that touch their cells add nothing (warned once). Cell scalars, a volume with fewer
 * than two points along an axis and an empty image are refused with a message.
 *
 * New() gives the OpenGL implementation (gumOpenGLPreIntegratedVolumeMapper, module
 * gum::RenderingVolumeOpenGL2) through VTK's object factory; this class alone cannot draw.
 */
#ifndef gumPreIntegratedVolumeMapper_h
#define gumPreIntegratedVolumeMapper_h

#include "gumRenderingVolumeModule.h"

#include <vtkVolumeMapper.h>

#include <memory>
#include <string>

class vtkFloatArray;
class vtkRenderer;
class vtkVolume;
class vtkWindow;
struct gumPreIntegratedVolumeFrame;

class GUMRENDERINGVOLUME_EXPORT gumPreIntegratedVolumeMapper : public vtkVolumeMapper
{
public:
  static gumPreIntegratedVolumeMapper* New();
  vtkTypeMacro(gumPreIntegratedVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    EXACT = 0,   ///< each pair integrated across the control points (default)
    FAST_2D = 1, ///< each pair from the 2D table of length Delta
    HYBRID = 2   ///< the 2D table, and the exact cubic in the voxel cells holding a feature
  };
  ///@{
  vtkSetClampMacro(Mode, int, EXACT, HYBRID);
  vtkGetMacro(Mode, int);
  void SetModeToExact() { this->SetMode(EXACT); }
  void SetModeToFast2D() { this->SetMode(FAST_2D); }
  void SetModeToHybrid() { this->SetMode(HYBRID); }
  ///@}

  enum TextureModes
  {
    FULL = 0,    ///< the whole volume in one R32F 3D texture (default)
    ADAPTIVE = 1 ///< an adaptive volume texture: index + packed textures (thesis §5.3)
  };
  ///@{
  vtkSetClampMacro(TextureMode, int, FULL, ADAPTIVE);
  vtkGetMacro(TextureMode, int);
  void SetTextureModeToFull() { this->SetTextureMode(FULL); }
  void SetTextureModeToAdaptive() { this->SetTextureMode(ADAPTIVE); }
  ///@}

  ///@{
  /// ADAPTIVE: the error bound as a fraction of the volume's finite scalar range (default 0.01:
  /// 1 % L∞). A negative or NaN bound is kept and refused at render time (error, nothing drawn);
  /// 0 keeps every non-constant block at full resolution.
  vtkSetMacro(AdaptiveErrorBound, double);
  vtkGetMacro(AdaptiveErrorBound, double);
  /// ADAPTIVE: the norm of the per-block error: 0 L∞ (default), 1 L2 (RMS over a block's points).
  enum AdaptiveNorms
  {
    LINF = 0,
    L2 = 1
  };
  vtkSetClampMacro(AdaptiveNorm, int, LINF, L2);
  vtkGetMacro(AdaptiveNorm, int);
  /// ADAPTIVE: points per block edge, shared face included: 2^k + 1 in [3, 129], default 9
  /// (other values are refused at render time); reduced to what the volume needs (the next power
  /// of two >= its longest N - 1, plus 1) for small volumes.
  vtkSetMacro(AdaptiveBlockSize, int);
  vtkGetMacro(AdaptiveBlockSize, int);
  /// ADAPTIVE: blocks whose points all lie in the closed AdaptiveEmptyRange (when
  /// UseAdaptiveEmptyRange; default off) are empty; they hold AdaptiveEmptyRange[0].
  vtkSetMacro(UseAdaptiveEmptyRange, bool);
  vtkGetMacro(UseAdaptiveEmptyRange, bool);
  vtkBooleanMacro(UseAdaptiveEmptyRange, bool);
  vtkSetVector2Macro(AdaptiveEmptyRange, double);
  vtkGetVector2Macro(AdaptiveEmptyRange, double);
  /// ADAPTIVE: points whose value has zero extinction under the transfer function are empty too
  /// (default off); the texture is then rebuilt when those zero intervals change. A block whose
  /// points are all transparent but whose trilinear field crosses an opaque interval between them
  /// is drawn empty (FULL draws that interval).
  vtkSetMacro(AdaptiveEmptyFromTransferFunction, bool);
  vtkGetMacro(AdaptiveEmptyFromTransferFunction, bool);
  vtkBooleanMacro(AdaptiveEmptyFromTransferFunction, bool);
  /// ADAPTIVE: sample the packed texture with the GPU's trilinear filter, the coordinate kept
  /// inside the block (default on: one filtered fetch, the filter FULL's texture uses, with its
  /// weights' precision: 8-bit fixed point on many GPUs); off: eight texel fetches interpolated
  /// in float, exactly the CPU lookup the builder's error guarantee is measured with.
  vtkSetMacro(AdaptiveHardwareFiltering, bool);
  vtkGetMacro(AdaptiveHardwareFiltering, bool);
  vtkBooleanMacro(AdaptiveHardwareFiltering, bool);
  ///@}

  enum SampleDistanceModes
  {
    AUTOMATIC = 0, ///< vtkOpenGLGPUVolumeRayCastMapper's: the smallest world spacing (default)
    VOXELS = 1,    ///< SampleDistance in voxels of the finest axis
    WORLD = 2      ///< SampleDistance in world units
  };
  ///@{
  vtkSetClampMacro(SampleDistanceMode, int, AUTOMATIC, WORLD);
  vtkGetMacro(SampleDistanceMode, int);
  /// VOXELS mode: (0, 1e6], default 1.
  vtkSetClampMacro(SampleDistance, double, 1e-6, 1e6);
  vtkGetMacro(SampleDistance, double);
  /// VOXELS with SampleDistance 1.
  void SetSampleDistanceToOneVoxel()
  {
    this->SetSampleDistanceMode(VOXELS);
    this->SetSampleDistance(1.0);
  }
  /// The world step Delta of the last frame (0 before the first).
  vtkGetMacro(LastSampleDistance, double);
  ///@}

  /// How the scalar opacity o(s) with unit distance u becomes the extinction (as
  /// gumReferenceRenderer's OpacityMapping).
  enum OpacityMappings
  {
    TRANSMITTANCE = 0,     ///< tau = -ln(1 - o) / u (VTK's image-data ray casters; default)
    LINEAR_ATTENUATION = 1 ///< tau = o / u (VTK's unstructured-grid mappers)
  };
  ///@{
  vtkSetClampMacro(OpacityMapping, int, TRANSMITTANCE, LINEAR_ATTENUATION);
  vtkGetMacro(OpacityMapping, int);
  void SetOpacityMappingToTransmittance() { this->SetOpacityMapping(TRANSMITTANCE); }
  void SetOpacityMappingToLinearAttenuation() { this->SetOpacityMapping(LINEAR_ATTENUATION); }
  ///@}

  ///@{
  /**
   * EXACT: integrate the trilinear field's exact cubic inside the voxel cells where it matters
   * (default on). Pre-integration of a pair of samples takes s linear between them, while the
   * trilinear field is a cubic along the ray inside each voxel cell; narrow transfer-function
   * features then follow the chord's slope instead of the field's. With ExactCells a step that
   * meets a block whose scalar range holds a control point strictly inside walks the voxel
   * cells it crosses; a cell whose 8 corners' range holds one is cut at the cubic's extrema, at
   * each control point it crosses and into chords within ChordTolerance of the cubic, every
   * piece integrated exactly. Cells whose range holds no control point (the transfer function
   * is linear over it) keep the pair: smooth regions cost nothing more. Off: every step is one
   * pair (the chord), as before.
   */
  vtkSetMacro(ExactCells, bool);
  vtkGetMacro(ExactCells, bool);
  vtkBooleanMacro(ExactCells, bool);
  /// ExactCells: the largest deviation of a chord from the cubic, as a fraction of the width of
  /// the transfer function's interval it lies in; [1e-5, 1], default 0.01 (at most 16 chords per
  /// part between two crossings).
  vtkSetClampMacro(ChordTolerance, double, 1e-5, 1.0);
  vtkGetMacro(ChordTolerance, double);
  ///@}

  ///@{
  /**
   * Flat isosurfaces through pre-integration (thesis §3.1.2, §5.1), the tet mappers' API: where
   * the trilinear field crosses an isovalue the ray composites IsoColor (the scalar running up
   * along the ray) or IsoBackColor (running down) times IsoOpacity, at the exact crossing of
   * the cell's cubic and in order with the volume (so they take the ExactCells path; FAST_2D
   * renders as EXACT while isovalues are set). A ray that touches an isovalue without crossing
   * it does not count it; a crossing on a voxel face counts once. Colours default to the colour
   * transfer function at the isovalue on both sides, opacity 1 (opaque: ends the ray there).
   * Non-finite isovalues are ignored with a warning.
   * Shaded isosurfaces (thesis §5.1): with the volume property's Shade on (component 0; in
   * ParaView the representation's Shade) each crossing is lit with the analytic gradient of
   * the voxel cell's trilinear field at the exact crossing, two-sided Blinn-Phong with the
   * property's Ambient, Diffuse, Specular and SpecularPower and the renderer's lights switched
   * on (directional; at most MaximumIsoLights, gumIsosurfaceLightingAdapter.h), the model of
   * gum::ShadeIsosurface, which gumReferenceRenderer evaluates in double. The volume itself
   * stays unshaded.
   */
  enum IsoLightLimits
  {
    MaximumIsoLights = 8 ///< the most lights a shaded isosurface uses
  };
  void SetNumberOfIsoValues(int n);
  int GetNumberOfIsoValues();
  void SetIsoValue(int i, double value);
  double GetIsoValue(int i);
  void SetIsoColor(int i, double r, double g, double b);
  void SetIsoBackColor(int i, double r, double g, double b);
  void SetIsoOpacity(int i, double opacity);
  /// Draw the isosurfaces only (no volume). Default false: isosurfaces and volume mixed.
  vtkSetMacro(IsoSurfacesOnly, bool);
  vtkGetMacro(IsoSurfacesOnly, bool);
  vtkBooleanMacro(IsoSurfacesOnly, bool);
  ///@}

  ///@{
  /// FAST_2D: table nodes per scalar axis; [2, 4096], default 256.
  vtkSetClampMacro(TableSize, int, 2, 4096);
  vtkGetMacro(TableSize, int);
  ///@}

  ///@{
  /// A ray stops once its opacity reaches this; [1e-3, 1], default 0.998 (what is left adds at
  /// most 0.002 = 0.51/255 to a pixel). 1: never before the box's exit.
  vtkSetClampMacro(EarlyTerminationOpacity, double, 1e-3, 1.0);
  vtkGetMacro(EarlyTerminationOpacity, double);
  /// Skip blocks whose scalar range is transparent (default on).
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  /// Cells per block edge of the min / max grid; [2, 256], default 8.
  vtkSetClampMacro(BlockSize, int, 2, 256);
  vtkGetMacro(BlockSize, int);
  /// Samples a ray may take; [1, 2^30], default 100,000 (rays that reach it stop).
  vtkSetClampMacro(MaximumSamplesPerRay, int, 1, 1 << 30);
  vtkGetMacro(MaximumSamplesPerRay, int);
  ///@}

  ///@{
  /// Keep 8- and 16-bit integer scalars native on the GPU (default on): uint8 / int8 as R8,
  /// uint16 / int16 as R16 (normalized, hardware trilinear filtering; signed types stored with
  /// the offset 128 / 32768, so every value, -128 and -32768 included, is kept), mapped back to
  /// data values in the shader by a scale and shift; 1 or 2 bytes per voxel instead of 4, in
  /// FULL and in ADAPTIVE's packed texture. float32 is always R32F; float64, 32- and 64-bit
  /// integers are converted to float32 (R32F; float64 rounds to float, integers above 2^24 lose
  /// their last bits). Off: every type as R32F.
  vtkSetMacro(NativeTextures, bool);
  vtkGetMacro(NativeTextures, bool);
  vtkBooleanMacro(NativeTextures, bool);
  ///@}

  ///@{
  /// HYBRID's empty-space skipping classifies a block by the integral functions' nodes its
  /// fetches can touch (default on; the block is transparent where they lie in one
  /// zero-extinction interval). Off, for tests only: by the block's own range, which is wrong
  /// where a zero interval ends between a node and the block's range (the negative control of
  /// hybrid_skipping_changes_no_pixel).
  vtkSetMacro(HybridSkipByNodes, bool);
  vtkGetMacro(HybridSkipByNodes, bool);
  ///@}

  ///@{
  /// Largest texture dimension: 0 (default) = the GL's GL_MAX_3D_TEXTURE_SIZE; a smaller value
  /// makes the mapper treat smaller volumes as too large (for tests of that limit).
  vtkSetClampMacro(MaximumTextureSize, int, 0, 1 << 30);
  vtkGetMacro(MaximumTextureSize, int);
  /// Largest number of bytes of the volume's textures (FULL: the volume; ADAPTIVE: packed +
  /// index); 0 (default) = no limit but the GPU's. A GPU memory budget, or a smaller GPU
  /// simulated in tests.
  vtkSetClampMacro(MaximumTextureBytes, double, 0.0, 1e18);
  vtkGetMacro(MaximumTextureBytes, double);
  /// TextureMode FULL with a volume over MaximumTextureSize / GL_MAX_3D_TEXTURE_SIZE or
  /// MaximumTextureBytes (default on): draw it with an adaptive texture instead — first at bound
  /// 0 (lossless: only constant blocks are coarsened, the image is FULL's up to float rounding;
  /// one message, no warning), else at AdaptiveErrorBound with the adaptive empty settings (a
  /// warning: the image may differ from FULL's within that bound); when neither fits, an error
  /// and nothing drawn. A FULL upload the GPU refuses (GL_OUT_OF_MEMORY) becomes a byte limit
  /// just below its size and the frame falls back the same way. Off: the error at once.
  /// GetLastTextureFallback tells which.
  vtkSetMacro(AutomaticAdaptiveFallback, bool);
  vtkGetMacro(AutomaticAdaptiveFallback, bool);
  vtkBooleanMacro(AutomaticAdaptiveFallback, bool);
  enum TextureFallbacks
  {
    NO_FALLBACK = 0,       ///< the TextureMode asked for
    LOSSLESS_ADAPTIVE = 1, ///< FULL too large: ADAPTIVE at bound 0
    BOUNDED_ADAPTIVE = 2   ///< FULL too large: ADAPTIVE at AdaptiveErrorBound
  };
  /// Tests: an upload of more bytes than this fails as a GL_OUT_OF_MEMORY would (0, default:
  /// off). A FULL upload that the GPU refuses (really or so simulated) falls back like a FULL
  /// texture over MaximumTextureBytes, with the bytes it tried as the limit.
  vtkSetClampMacro(SimulatedGPUMemoryBytes, double, 0.0, 1e18);
  vtkGetMacro(SimulatedGPUMemoryBytes, double);
  /// What the last frame did about a FULL texture that did not fit (NO_FALLBACK otherwise).
  vtkGetMacro(LastTextureFallback, int);
  /// The TextureMode the last frame rendered with (ADAPTIVE after a fallback).
  vtkGetMacro(LastTextureMode, int);
  /// The fallback's message ("" without a fallback).
  const char* GetTextureFallbackMessage() { return this->TextureFallbackMessage.c_str(); }
  ///@}

  ///@{
  /// Read the rays' counters back after each frame (GetLastSamples, ...); default on. Costs one
  /// read of a float image of the viewport's size.
  vtkSetMacro(ComputeStatistics, bool);
  vtkGetMacro(ComputeStatistics, bool);
  vtkBooleanMacro(ComputeStatistics, bool);
  ///@}

  ///@{
  /// Statistics of the last frame (the ray counters only with ComputeStatistics).
  vtkGetMacro(LastDrawTime, double);             ///< seconds of the GPU part (uploads, rays)
  vtkGetMacro(LastRays, vtkIdType);              ///< rays that met the volume
  vtkGetMacro(LastSamples, double);              ///< samples taken, all rays
  vtkGetMacro(LastBlockSkips, double);           ///< jumps over transparent blocks, all rays
  vtkGetMacro(LastTerminatedRays, vtkIdType);    ///< rays stopped by EarlyTerminationOpacity
  vtkGetMacro(LastTransparentBlocks, vtkIdType); ///< blocks classified transparent
  vtkGetMacro(LastHotCells, vtkIdType);          ///< HYBRID: voxel cells integrated on their cubic
  vtkGetMacro(LastExactCellBlocks, vtkIdType);   ///< blocks whose cells are walked (ExactCells)
  vtkGetMacro(NumberOfBlocks, vtkIdType);        ///< blocks of the min / max grid
  vtkGetMacro(NumberOfTextureUploads, int);      ///< volume uploads since creation
  vtkGetMacro(NumberOfBlockGridBuilds, int);     ///< min / max grids built since creation
  vtkGetMacro(NumberOfTransferFunctionUpdates, int); ///< table / control-point changes
  vtkGetMacro(NumberOfNonFiniteVoxels, vtkIdType);   ///< NaN / Inf voxels of the input
  /// Bytes per voxel (FULL) or packed texel (ADAPTIVE) of the last frame's volume texture: 1
  /// (R8), 2 (R16) or 4 (R32F); 4 before the first frame.
  vtkGetMacro(TextureBytesPerVoxel, int);
  /// Bytes of the volume's textures in the last frame's TextureMode: FULL TextureBytesPerVoxel
  /// per voxel; ADAPTIVE the packed texture (as many per texel) + the index texture (16 per
  /// block).
  vtkGetMacro(TextureMemoryBytes, double);
  /// Bytes FULL uses for the same volume (TextureBytesPerVoxel per voxel), in either mode.
  vtkGetMacro(FullTextureMemoryBytes, double);
  vtkGetMacro(NumberOfAdaptiveBuilds, int); ///< adaptive textures built since creation
  /// ADAPTIVE: the error the chosen norm reached outside empty blocks, in scalar units (L∞: the
  /// largest |lookup - voxel| over those points) and the absolute bound it was held to.
  vtkGetMacro(AdaptiveErrorReached, double);
  vtkGetMacro(AdaptiveMaxError, double);      ///< L∞ outside empty blocks, scalar units
  vtkGetMacro(AdaptiveEmptyError, double);    ///< largest |voxel - empty value| in empty blocks
  vtkGetMacro(AdaptiveAbsoluteBound, double); ///< AdaptiveErrorBound x the scalar range
  vtkGetMacro(AdaptiveEmptyBlocks, vtkIdType);
  vtkGetVector3Macro(AdaptivePackedDimensions, int);
  vtkGetMacro(LastAdaptiveBlockSize, int); ///< the block size the texture was built with
  /// Whether the last frame clipped the rays by the scene's depth buffer.
  vtkGetMacro(LastFrameUsedSceneDepth, bool);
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

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  gumPreIntegratedVolumeMapper();
  ~gumPreIntegratedVolumeMapper() override;

  /// The device-free part of a frame: checks the input, rebuilds what changed (float voxels,
  /// block grid, transfer function, block classification), the step and the camera. Returns
  /// false when there is nothing to draw (after reporting why).
  bool PrepareFrame(vtkRenderer* ren, vtkVolume* vol);
  /// ADAPTIVE: (re)builds the adaptive texture and its skip grid when its inputs changed;
  /// lossless: at bound 0 without empty blocks (FULL's fallback).
  bool UpdateAdaptiveTexture(bool lossless = false);
  /// TextureMode FULL over the limits: switches the frame to a fitting adaptive texture (see
  /// AutomaticAdaptiveFallback); false (after an error) when none fits.
  bool FallBackToAdaptive();

  /// GL_MAX_3D_TEXTURE_SIZE of the device (set by the device implementation; 0: unknown).
  int DeviceMaximumTextureSize = 0;
  /// Bytes below those of a FULL texture the device could not hold (0: none refused yet).
  double DeviceTextureBytesLimit = 0.0;

  int Mode = EXACT;
  int TextureMode = FULL;
  int SampleDistanceMode = AUTOMATIC;
  double SampleDistance = 1.0;
  int OpacityMapping = TRANSMITTANCE;
  int TableSize = 256;
  bool ExactCells = true;
  bool IsoSurfacesOnly = false;
  double ChordTolerance = 0.01;
  double EarlyTerminationOpacity = 0.998;
  bool EmptySpaceSkipping = true;
  int BlockSize = 8;
  int MaximumSamplesPerRay = 100000;
  int MaximumTextureSize = 0;
  double MaximumTextureBytes = 0.0;
  double SimulatedGPUMemoryBytes = 0.0;
  bool HybridSkipByNodes = true;
  bool AutomaticAdaptiveFallback = true;
  bool NativeTextures = true;
  int LastTextureFallback = NO_FALLBACK;
  int LastTextureMode = FULL;
  std::string TextureFallbackMessage;
  int TextureBytesPerVoxel = 4;
  bool ComputeStatistics = true;
  double AdaptiveErrorBound = 0.01;
  int AdaptiveNorm = LINF;
  int AdaptiveBlockSize = 9;
  bool UseAdaptiveEmptyRange = false;
  double AdaptiveEmptyRange[2] = { 0.0, 0.0 };
  bool AdaptiveEmptyFromTransferFunction = false;
  bool AdaptiveHardwareFiltering = true;

  double TextureMemoryBytes = 0.0;
  double FullTextureMemoryBytes = 0.0;
  int NumberOfAdaptiveBuilds = 0;
  double AdaptiveErrorReached = 0.0;
  double AdaptiveMaxError = 0.0;
  double AdaptiveEmptyError = 0.0;
  double AdaptiveAbsoluteBound = 0.0;
  vtkIdType AdaptiveEmptyBlocks = 0;
  int AdaptivePackedDimensions[3] = { 0, 0, 0 };
  int LastAdaptiveBlockSize = 0;
  double LastSampleDistance = 0.0;
  double LastDrawTime = 0.0;
  vtkIdType LastRays = 0;
  double LastSamples = 0.0;
  double LastBlockSkips = 0.0;
  vtkIdType LastTerminatedRays = 0;
  vtkIdType LastTransparentBlocks = 0;
  vtkIdType LastExactCellBlocks = 0;
  vtkIdType LastHotCells = 0;
  vtkIdType NumberOfBlocks = 0;
  int NumberOfTextureUploads = 0;
  int NumberOfBlockGridBuilds = 0;
  int NumberOfTransferFunctionUpdates = 0;
  vtkIdType NumberOfNonFiniteVoxels = 0;
  bool LastFrameUsedSceneDepth = false;
  bool CaptureImage = false;
  vtkFloatArray* CapturedImage = nullptr;
  int CapturedImageSize[2] = { 0, 0 };
  std::string RendererString;

  std::unique_ptr<gumPreIntegratedVolumeFrame> Frame;

private:
  gumPreIntegratedVolumeMapper(const gumPreIntegratedVolumeMapper&) = delete;
  void operator=(const gumPreIntegratedVolumeMapper&) = delete;
};

#endif
