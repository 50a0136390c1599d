// SPDX-License-Identifier: BSD-3-Clause
#include "gumImageMetrics.h"

#include "gum/ImageMetrics.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <cstdint>
#include <string>
#include <vector>

vtkStandardNewMacro(gumImageMetrics);

void gumImageMetrics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

namespace
{
/// A core view of an image's active point scalars (converted to double when the type has no
/// view of its own); keeps the conversion alive.
struct ImageAccess
{
  gum::ImageView view;
  std::vector<double> converted;
  std::string error;

  bool Set(vtkImageData* image, double scale)
  {
    if (!image)
    {
      this->error = "no image";
      return false;
    }
    int dims[3];
    image->GetDimensions(dims);
    vtkDataArray* scalars = image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr;
    if (!scalars)
    {
      this->error = "the image has no point scalars";
      return false;
    }
    if (dims[2] != 1)
    {
      this->error = "the image is not 2D (z dimension " + std::to_string(dims[2]) + ")";
      return false;
    }
    if (scalars->GetNumberOfTuples() != vtkIdType(dims[0]) * dims[1])
    {
      this->error = "the scalars do not match the image dimensions";
      return false;
    }
    const int c = scalars->GetNumberOfComponents();
    void* data = scalars->GetVoidPointer(0);
    switch (scalars->GetDataType())
    {
      case VTK_UNSIGNED_CHAR:
        this->view =
          gum::ImageView(static_cast<const std::uint8_t*>(data), dims[0], dims[1], c, scale);
        return true;
      case VTK_FLOAT:
        this->view = gum::ImageView(static_cast<const float*>(data), dims[0], dims[1], c, scale);
        return true;
      case VTK_DOUBLE:
        this->view = gum::ImageView(static_cast<const double*>(data), dims[0], dims[1], c, scale);
        return true;
      default:
        break;
    }
    const vtkIdType n = scalars->GetNumberOfTuples();
    this->converted.resize(std::size_t(n) * c);
    for (vtkIdType p = 0; p < n; ++p)
    {
      for (int k = 0; k < c; ++k)
      {
        this->converted[std::size_t(p) * c + k] = scalars->GetComponent(p, k);
      }
    }
    this->view = gum::ImageView(this->converted.data(), dims[0], dims[1], c, scale);
    return true;
  }
};

/// Both views, or false (with a warning) when an image cannot be read or they differ.
bool Prepare(
  vtkImageData* a, vtkImageData* b, double scaleA, double scaleB, ImageAccess& va, ImageAccess& vb)
{
  if (!va.Set(a, scaleA) || !vb.Set(b, scaleB))
  {
    vtkGenericWarningMacro(
      "gumImageMetrics: " << (va.error.empty() ? vb.error : va.error) << "; result -1");
    return false;
  }
  const gum::Status st = gum::CheckComparable(va.view, vb.view);
  if (!st.IsOk())
  {
    vtkGenericWarningMacro("gumImageMetrics: " << st.message << "; result -1");
    return false;
  }
  return true;
}

double Scale(vtkImageData* image, double requested)
{
  return requested > 0.0 ? requested : gumImageMetrics::DefaultValueScale(image);
}

using View = const gum::ImageView&;

/// metric(view of a, view of b) at the given value scale (0: each image's default), or -1 where
/// the images cannot be compared (Prepare warns).
template <typename Metric>
double Measure(vtkImageData* a, vtkImageData* b, double valueScale, Metric metric)
{
  ImageAccess va, vb;
  if (!Prepare(a, b, Scale(a, valueScale), Scale(b, valueScale), va, vb))
  {
    return -1.0;
  }
  return metric(va.view, vb.view);
}
} // namespace

double gumImageMetrics::DefaultValueScale(vtkImageData* image)
{
  vtkDataArray* s = image && image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr;
  if (s && (s->GetDataType() == VTK_FLOAT || s->GetDataType() == VTK_DOUBLE))
  {
    return 255.0;
  }
  return 1.0;
}

double gumImageMetrics::MaxError(vtkImageData* a, vtkImageData* b)
{
  return gumImageMetrics::MaxError(a, b, 0.0);
}

double gumImageMetrics::MaxError(vtkImageData* a, vtkImageData* b, double valueScale)
{
  return Measure(a, b, valueScale, [](View x, View y) { return gum::MaxError(x, y); });
}

double gumImageMetrics::RMSError(vtkImageData* a, vtkImageData* b)
{
  return gumImageMetrics::RMSError(a, b, 0.0);
}

double gumImageMetrics::RMSError(vtkImageData* a, vtkImageData* b, double valueScale)
{
  return Measure(a, b, valueScale, [](View x, View y) { return gum::RMSError(x, y); });
}

double gumImageMetrics::PercentileError(vtkImageData* a, vtkImageData* b, double q)
{
  return gumImageMetrics::PercentileError(a, b, q, 0.0);
}

double gumImageMetrics::PercentileError(
  vtkImageData* a, vtkImageData* b, double q, double valueScale)
{
  return Measure(a, b, valueScale, [q](View x, View y) {
    double value = -1.0;
    const gum::Status st = gum::PercentilePixelError(x, y, q, value);
    if (!st.IsOk())
    {
      vtkGenericWarningMacro("gumImageMetrics: " << st.message << "; result -1");
      return -1.0;
    }
    return value;
  });
}

double gumImageMetrics::SSIM(vtkImageData* a, vtkImageData* b)
{
  return gumImageMetrics::SSIM(a, b, 0.0);
}

double gumImageMetrics::SSIM(vtkImageData* a, vtkImageData* b, double valueScale)
{
  return Measure(a, b, valueScale, [](View x, View y) { return gum::SSIM(x, y); });
}

double gumImageMetrics::ChannelMaxError(
  vtkImageData* a, vtkImageData* b, int component, double valueScale)
{
  return Measure(a, b, valueScale, [component](View x, View y) {
    gum::ImageErrors e;
    gum::CompareImages(x, y, e);
    if (component < 0 || component >= e.components)
    {
      vtkGenericWarningMacro("gumImageMetrics: no component " << component << "; result -1");
      return -1.0;
    }
    return e.channelMax[component];
  });
}
