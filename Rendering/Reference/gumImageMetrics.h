// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumImageMetrics
 * @brief Image error metrics in units of 1/255 (max, RMS, percentile of the per-pixel error,
 * SSIM) for two vtkImageData: the functions every gum test and benchmark uses.
 *
 * Thin static wrappers of gum::CompareImages, gum::PercentilePixelError and
 * gum::StructuralSimilarity (gum/ImageMetrics.h, where the definitions are): C++, Python
 * (Testing/Python/gum_image_metrics.py calls these) and the benchmarks get the same numbers.
 *
 * Both images must have the same x and y dimensions (z = 1) and active point scalars with the
 * same number of components (1 to 4). Values are converted to 1/255 by `valueScale` (> 0; 0 or
 * less means the default); the variants without it use 1 for integer arrays (8-bit images: 255
 * is 255) and 255 for float and double arrays (values in [0, 1], e.g. gumReferenceRenderer's
 * output). Images that cannot be compared (different sizes or components, no scalars, NaN/Inf
 * values) give -1 and a warning.
 *
 * SSIM: luminance 0.299 R + 0.587 G + 0.114 B (first component for 1-2 components; alpha
 * ignored), 11 x 11 Gaussian window of deviation 1.5, K1 = 0.01, K2 = 0.03, L = 255, mean over
 * the windows inside the image (Wang et al. 2004).
 */
#ifndef gumImageMetrics_h
#define gumImageMetrics_h

#include "gumRenderingReferenceModule.h"

#include <vtkObject.h>

class vtkImageData;

class GUMRENDERINGREFERENCE_EXPORT gumImageMetrics : public vtkObject
{
public:
  static gumImageMetrics* New();
  vtkTypeMacro(gumImageMetrics, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Largest per-pixel, per-component difference, in 1/255 (-1 when not comparable).
  static double MaxError(vtkImageData* a, vtkImageData* b);
  static double MaxError(vtkImageData* a, vtkImageData* b, double valueScale);
  ///@}

  ///@{
  /// Root mean square difference over all pixels and components, in 1/255.
  static double RMSError(vtkImageData* a, vtkImageData* b);
  static double RMSError(vtkImageData* a, vtkImageData* b, double valueScale);
  ///@}

  ///@{
  /// The q-th percentile (0-100) of the per-pixel error (max over components), in 1/255, with
  /// numpy's linear interpolation.
  static double PercentileError(vtkImageData* a, vtkImageData* b, double q);
  static double PercentileError(vtkImageData* a, vtkImageData* b, double q, double valueScale);
  ///@}

  ///@{
  /// Mean structural similarity of the luminances (1 for identical images, -1 when not
  /// comparable; SSIM itself lies in [-1, 1]).
  static double SSIM(vtkImageData* a, vtkImageData* b);
  static double SSIM(vtkImageData* a, vtkImageData* b, double valueScale);
  ///@}

  /// Largest difference of one component (0-3), in 1/255.
  static double ChannelMaxError(vtkImageData* a, vtkImageData* b, int component, double valueScale);

  /// The default value scale of an image: 255 for float/double scalars, 1 otherwise.
  static double DefaultValueScale(vtkImageData* image);

protected:
  gumImageMetrics() = default;
  ~gumImageMetrics() override = default;

private:
  gumImageMetrics(const gumImageMetrics&) = delete;
  void operator=(const gumImageMetrics&) = delete;
};

#endif
