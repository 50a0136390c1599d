// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumReferenceRenderer
 * @brief Ground-truth volume rendering of a tetrahedral vtkUnstructuredGrid or of a vtkImageData
 * into a vtkImageData: one ray per pixel, walked cell by cell through the mesh (also non-convex
 * meshes, cavities, several components) or voxel cell by voxel cell through the image, and
 * integrated exactly (tetrahedra) or to convergence (the trilinear field of image data).
 *
 * Input: a vtkUnstructuredGrid of tetrahedra or a vtkImageData (any other data set is an error),
 * with the point scalar selected by SetInputArrayToProcess(0, 0, 0, POINTS, name) (default: the
 * active point scalars; for image data component 0 of a multi-component array, cell data is an
 * error: convert it with vtkCellDataToPointData).
 * Parameters: a vtkVolumeProperty (its colour transfer function, scalar opacity function and
 * scalar opacity unit distance of component 0, converted by gumTransferFunctionAdapter over the
 * scalar range of the data, with the chosen OpacityMapping), a vtkCamera (position, focal point,
 * view up, parallel projection, view angle, parallel scale) and an image size.
 *
 * Cells flagged nonzero in the cell array ImaginaryArrayName (default "Imaginary", as
 * gumConvexify writes it) are walked through but not integrated, as the mappers do: a
 * convexified mesh renders as the mesh it was made of.
 *
 * Output: a vtkImageData of Size[0] x Size[1] x 1 pixels (spacing 1, origin 0; row 0 at the
 * bottom, like a render window) with the point array "gumRGBA": float RGBA with associated
 * (premultiplied) colour, over a transparent black background, i.e. exactly what compositing
 * the mesh over black gives. Field data: gumNumberOfRays, gumNumberOfHitRays,
 * gumNumberOfSegments, gumNumberOfStuckWalks.
 *
 * Rays pass through pixel centres (gum::Camera; see PixelOffset). vtkCamera's conventions
 * apply (a horizontal view angle is converted), except that window centre, view shear, off-axis
 * and stereo projection are ignored and there are no clipping planes: everything in front of the
 * eye (of the camera plane, for parallel projection) is rendered.
 *
 * Each segment is integrated by gum::ExactSegmentShader (adaptive Gauss-Kronrod of Eq. 3.1 on the
 * pieces where the transfer function is linear, thesis §2.4, §3.1): the result is the reference
 * every gum renderer's error is measured against (gumImageMetrics).
 *
 * Image data (gum::ImageReferenceRenderer; thesis §5.1's setting): the trilinear field of the
 * voxel cells, each ray clipped to the bounding box of the points, cut at every voxel face and
 * at every crossing of a transfer-function node, integrated by adaptive Gauss-Kronrod to a
 * residual of about 1e-13 per pixel (GetMaxResidual, field data gumMaxResidual). A rotation in
 * the image's direction matrix is applied (other direction matrices are an error); a grid of one
 * point along an axis (a 2D image) renders transparent with a warning; voxel cells with a NaN
 * corner are transparent (warning); gumNumberOfSegments counts the voxel-cell parts of the rays.
 *
 * Kraus 2003 §2.4 (ray integration), §2.8 question 1 (non-convex boundaries), §3.3 (walking
 * from cell to cell). @sa gum::ReferenceRenderer, gum::RayWalker, gumImageMetrics
 */
#ifndef gumReferenceRenderer_h
#define gumReferenceRenderer_h

#include "gumRenderingReferenceModule.h"

#include <vtkImageAlgorithm.h>

#include <memory>

class vtkCamera;
class vtkDataArray;
class vtkIdList;
class vtkImageData;
class vtkLight;
class vtkLightCollection;
class vtkVolumeProperty;
namespace gum
{
class TransferFunction;
}

class GUMRENDERINGREFERENCE_EXPORT gumReferenceRenderer : public vtkImageAlgorithm
{
public:
  static gumReferenceRenderer* New();
  vtkTypeMacro(gumReferenceRenderer, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The view (required). Only its parameters are read; it is not modified.
  void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// Colour, scalar opacity and unit distance of component 0 (required).
  void SetVolumeProperty(vtkVolumeProperty* property);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  /// How the scalar opacity o(s) with unit distance u becomes the extinction tau(s).
  enum OpacityMappings
  {
    /// tau = -ln(1 - o) / u: o is the opacity of a slab of thickness u, as in VTK's ray
    /// casters of image data (vtkGPUVolumeRayCastMapper, vtkFixedPointVolumeRayCastMapper).
    TRANSMITTANCE = 0,
    /// tau = o / u: o is an attenuation coefficient, as in VTK's unstructured-grid mappers
    /// (vtkProjectedTetrahedraMapper, ParaView's Volume representation of an unstructured grid;
    /// vtkUnstructuredGridLinearRayIntegrator and its relatives): 0.9/255 RMS from
    /// vtkProjectedTetrahedraMapper on a smooth ramp, where TRANSMITTANCE is 6.1/255 away.
    /// Default, as in gum's mappers.
    LINEAR_ATTENUATION = 1
  };

  ///@{
  /// One of OpacityMappings (default LINEAR_ATTENUATION); see gumTransferFunctionAdapter.
  vtkSetClampMacro(OpacityMapping, int, TRANSMITTANCE, LINEAR_ATTENUATION);
  vtkGetMacro(OpacityMapping, int);
  void SetOpacityMappingToTransmittance() { this->SetOpacityMapping(TRANSMITTANCE); }
  void SetOpacityMappingToLinearAttenuation() { this->SetOpacityMapping(LINEAR_ATTENUATION); }
  ///@}

  ///@{
  /// Cell array flagging imaginary cells (nonzero: walked through, not integrated); default
  /// "Imaginary" (gumConvexify's). Empty or absent from the input: every cell is integrated.
  vtkSetStringMacro(ImaginaryArrayName);
  vtkGetStringMacro(ImaginaryArrayName);
  ///@}

  ///@{
  /// Image width and height in pixels (default 256 x 256; each at least 1; at most
  /// gum::MaximumReferencePixels = 2^28 pixels in all, larger is an error).
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /// Where in its pixel each ray passes, in pixels from the pixel's lower-left corner (default
  /// 0.5, 0.5: the centre). 0, 0 casts through the lower-left corners, like VTK's
  /// vtkUnstructuredGridVolumeRayCastMapper (to compare with it).
  vtkSetVector2Macro(PixelOffset, double);
  vtkGetVector2Macro(PixelOffset, double);
  ///@}

  ///@{
  /**
   * Flat isosurfaces (image data only; with a tetrahedral input they are ignored with a
   * warning), as the pre-integrated mappers define them: where a ray's scalar crosses isovalue i
   * it composites IsoColor (scalar running up along the ray) or IsoBackColor (running down)
   * times IsoOpacity and is attenuated by 1 - IsoOpacity; an opaque one (default opacity 1) ends
   * the ray. Colours default to the colour transfer function at the isovalue.
   */
  void SetNumberOfIsoValues(int n);
  int GetNumberOfIsoValues();
  void SetIsoValue(int i, double value);
  double GetIsoValue(int i);
  void SetIsoColor(int i, double r, double g, double b);
  void SetIsoBackColor(int i, double r, double g, double b);
  void SetIsoOpacity(int i, double opacity);
  /// Render only the isosurfaces, not the volume (default off).
  vtkSetMacro(IsoSurfacesOnly, bool);
  vtkGetMacro(IsoSurfacesOnly, bool);
  vtkBooleanMacro(IsoSurfacesOnly, bool);
  ///@}

  ///@{
  /**
   * Shaded isosurfaces (image data): with the volume property's Shade on (component 0), every
   * isosurface crossing is lit as gumPreIntegratedVolumeMapper lights it (thesis §5.1;
   * gum::ShadeIsosurface: two-sided Blinn-Phong with the property's Ambient, Diffuse, Specular,
   * SpecularPower), with the exact gradient of the voxel cell's trilinear field at the crossing.
   * The lights: those added here that are switched on (gumIsosurfaceLightingAdapter.h: a
   * headlight shines along the view direction, camera lights follow the camera), none: one
   * headlight, as vtkRenderer's automatic light. Pass a renderer's lights with AddLight to
   * compare with a mapper in that renderer. The volume itself is not shaded.
   */
  void AddLight(vtkLight* light);
  void RemoveAllLights();
  vtkLightCollection* GetLights();
  ///@}

  ///@{
  /// Results of the last execution.
  vtkGetMacro(NumberOfSegments, vtkIdType);
  vtkGetMacro(NumberOfHitRays, vtkIdType);
  vtkGetMacro(NumberOfStuckWalks, vtkIdType);
  vtkGetMacro(RenderTime, double);
  /// Image data: the largest estimated colour error of a pixel (the integration residual, see
  /// gum::ImageReferenceRenderer); 0 for tetrahedra (integrated to rounding, gum::IntegrateSegment).
  vtkGetMacro(MaxResidual, double);
  /// Points the transfer-function conversion added to VTK's nodes to follow curved intervals
  /// (colour spaces other than RGB, midpoints, sharpness; see gumTransferFunctionAdapter).
  vtkGetMacro(NumberOfAddedControlPoints, int);
  /// gum colour and extinction nodes the volume property became.
  vtkGetMacro(NumberOfControlPoints, int);
  ///@}

  /**
   * The cells that the ray of pixel (i, j) meets, front to back, each once per crossing (the
   * visibility-sorting oracle), for the input, camera and size of the last Update. Returns the
   * number of cells, or -1 (and an empty list) before a successful Update and for image data.
   */
  vtkIdType GetPixelCells(int i, int j, vtkIdList* cells);

  vtkMTimeType GetMTime() override;

protected:
  gumReferenceRenderer();
  ~gumReferenceRenderer() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Image-data input: the whole extent (the output's extent is the image, not the volume's).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  /// The volume property as a gum transfer function over the range of `array` (component 0).
  bool MakeTransferFunction(vtkDataArray* array, gum::TransferFunction& tf);
  /// The image-data path of RequestData (output already sized and cleared).
  int RenderImage(vtkImageData* input, vtkImageData* output);

  gumReferenceRenderer(const gumReferenceRenderer&) = delete;
  void operator=(const gumReferenceRenderer&) = delete;

  vtkCamera* Camera = nullptr;
  vtkVolumeProperty* VolumeProperty = nullptr;
  int Size[2] = { 256, 256 };
  int OpacityMapping = LINEAR_ATTENUATION;
  double PixelOffset[2] = { 0.5, 0.5 };
  bool IsoSurfacesOnly = false;
  char* ImaginaryArrayName = nullptr;
  vtkIdType NumberOfSegments = 0;
  vtkIdType NumberOfHitRays = 0;
  vtkIdType NumberOfStuckWalks = 0;
  double RenderTime = 0.0;
  double MaxResidual = 0.0;
  int NumberOfAddedControlPoints = 0;
  int NumberOfControlPoints = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
