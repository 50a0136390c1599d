// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImageMetrics.h
 * @brief Image error metrics shared by every gum test and benchmark: per-channel and per-pixel
 * maximum and RMS error in units of 1/255, percentiles of the per-pixel error, and SSIM.
 *
 * gum measures every renderer against the reference renderer (gum::ReferenceRenderer) with these
 * functions, from C++ (the core), from VTK (gumImageMetrics) and from Python
 * (Testing/Python/gum_image_metrics.py calls gumImageMetrics), so a number means the same thing
 * everywhere.
 *
 * Images are non-owning ImageView's of width x height pixels with 1 to 4 interleaved components,
 * row-major (the row order does not matter for the errors; SSIM only needs rows to be rows).
 * Values are converted to units of 1/255 by a scale: 8-bit images use 1 (a value of 255 is 255),
 * float and double images default to 255 (values in [0, 1], e.g. gum::ReferenceImage::rgba); a
 * float image already in [0, 255] uses scale 1.
 *
 * Definitions (a, b: the two images, in 1/255; n pixels, c components):
 *  - max error: max over pixels and components of |a - b|;
 *  - RMS error: sqrt(sum (a - b)^2 / (n c)) over pixels and components; per-channel versions over
 *    the pixels of one component;
 *  - per-pixel error: max over the components of |a - b| at that pixel; its q-th percentile uses
 *    linear interpolation between order statistics at rank q / 100 (n - 1) (numpy's default);
 *  - SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) on the luminance Y = 0.299 R + 0.587 G + 0.114 B
 *    (images with 3 or 4 components; the first component otherwise; alpha is ignored, so a
 *    premultiplied image is compared as composited over black), with their standard parameters:
 *    an 11 x 11 Gaussian window of standard deviation 1.5 (normalised to sum 1), K1 = 0.01,
 *    K2 = 0.03, dynamic range L = 255, i.e. C1 = (0.01 L)^2, C2 = (0.03 L)^2; the mean over every
 *    window position that lies inside the image (MATLAB ssim_index's 'valid' region, without
 *    downsampling). An image narrower or lower than 11 pixels uses, in that direction, the
 *    largest odd window that fits (Gaussian weights of the same deviation, renormalised).
 *    Identical images give exactly 1.
 */
#ifndef gum_ImageMetrics_h
#define gum_ImageMetrics_h

#include "gum/Status.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gum
{

/// Non-owning view of an image with interleaved components (float, double or 8-bit).
class ImageView
{
public:
  ImageView() = default;
  /// @param scale multiplies every value to give units of 1/255 (255 for values in [0, 1])
  ImageView(const float* data, int width, int height, int components, double scale = 255.0)
    : F(data), Width(width), Height(height), Components(components), Scale(scale)
  {
  }
  ImageView(const double* data, int width, int height, int components, double scale = 255.0)
    : D(data), Width(width), Height(height), Components(components), Scale(scale)
  {
  }
  ImageView(const std::uint8_t* data, int width, int height, int components, double scale = 1.0)
    : U(data), Width(width), Height(height), Components(components), Scale(scale)
  {
  }
  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }
  int GetComponents() const { return this->Components; }
  std::int64_t NumberOfPixels() const { return std::int64_t(this->Width) * this->Height; }
  bool HasData() const { return this->F || this->D || this->U; }
  /// Component c of pixel p in units of 1/255.
  double Value(std::int64_t p, int c) const
  {
    const std::int64_t k = p * this->Components + c;
    const double v = this->F ? double(this->F[k]) : (this->D ? this->D[k] : double(this->U[k]));
    return v * this->Scale;
  }
  /// Luminance of pixel p (see the file documentation), in 1/255.
  double Luminance(std::int64_t p) const;

private:
  const float* F = nullptr;
  const double* D = nullptr;
  const std::uint8_t* U = nullptr;
  int Width = 0;
  int Height = 0;
  int Components = 0;
  double Scale = 1.0;
};

/// Errors between two images, in units of 1/255.
struct ImageErrors
{
  double maxError = 0.0;              ///< over pixels and components
  double rmsError = 0.0;              ///< over pixels and components
  std::array<double, 4> channelMax{}; ///< per component (unused components 0)
  std::array<double, 4> channelRMS{}; ///< per component
  std::int64_t pixels = 0;            ///< number of pixels compared
  int components = 0;                 ///< number of components compared
  std::int64_t differingPixels = 0;   ///< pixels with a per-pixel error > 0
};

/**
 * Checks that two images can be compared: same width, height and number of components (1-4),
 * data present, no NaN or infinite value (a NaN would silently pass every threshold).
 */
Status CheckComparable(const ImageView& a, const ImageView& b);

/// Max and RMS errors, per image and per channel. Error when the images are not comparable.
Status CompareImages(const ImageView& a, const ImageView& b, ImageErrors& errors);

/// The per-pixel error (max over components of |a - b|, 1/255) of every pixel.
Status PixelErrors(const ImageView& a, const ImageView& b, std::vector<double>& errors);

/// The q-th percentile (q in [0, 100]) of the per-pixel error, numpy's linear interpolation.
Status PercentilePixelError(const ImageView& a, const ImageView& b, double q, double& value);

/// Mean SSIM of the luminances (see the file documentation); 1 for identical images.
Status StructuralSimilarity(const ImageView& a, const ImageView& b, double& ssim);

/// Convenience: max error, or -1 when the images are not comparable.
double MaxError(const ImageView& a, const ImageView& b);
/// Convenience: RMS error, or -1 when the images are not comparable.
double RMSError(const ImageView& a, const ImageView& b);
/// Convenience: SSIM, or -1 when the images are not comparable (SSIM itself is in [-1, 1]).
double SSIM(const ImageView& a, const ImageView& b);

} // namespace gum

#endif
