// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImageGrid.h
 * @brief A no-copy view of uniform-grid (image) data, the image counterpart of the tet-mesh
 * views: dimensions, origin, spacing and one component of a scalar array of any type.
 *
 * Used by the uniform-grid algorithms (thesis §5.2: critical points, topology-guided
 * downsampling). The view is templated on the scalar type; ScalarType names the type at run
 * time (the VTK adapter maps VTK's type ids onto it) and DispatchScalarType() calls a generic
 * function with the typed view. Points are ordered x fastest, then y, then z (VTK's order); a
 * 2D image is one with a dimension of 1 along any axis.
 */
#ifndef gum_ImageGrid_h
#define gum_ImageGrid_h

#include "gum/Status.h"

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace gum
{

/// Run-time tag of the scalar types an ImageGrid can view (VTK's numeric types).
enum class ScalarType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

/// Name of a scalar type ("uint8", "float32", ...).
inline const char* ScalarTypeName(ScalarType t)
{
  switch (t)
  {
    case ScalarType::Int8:
      return "int8";
    case ScalarType::UInt8:
      return "uint8";
    case ScalarType::Int16:
      return "int16";
    case ScalarType::UInt16:
      return "uint16";
    case ScalarType::Int32:
      return "int32";
    case ScalarType::UInt32:
      return "uint32";
    case ScalarType::Int64:
      return "int64";
    case ScalarType::UInt64:
      return "uint64";
    case ScalarType::Float32:
      return "float32";
    case ScalarType::Float64:
      return "float64";
  }
  return "unknown";
}

template <typename T>
struct ScalarTypeOf;
#define GUM_SCALAR_TYPE_OF(CType, Tag)                                                             \
  template <>                                                                                      \
  struct ScalarTypeOf<CType>                                                                       \
  {                                                                                                \
    static constexpr ScalarType value = ScalarType::Tag;                                           \
  };
GUM_SCALAR_TYPE_OF(std::int8_t, Int8)
GUM_SCALAR_TYPE_OF(std::uint8_t, UInt8)
GUM_SCALAR_TYPE_OF(std::int16_t, Int16)
GUM_SCALAR_TYPE_OF(std::uint16_t, UInt16)
GUM_SCALAR_TYPE_OF(std::int32_t, Int32)
GUM_SCALAR_TYPE_OF(std::uint32_t, UInt32)
GUM_SCALAR_TYPE_OF(std::int64_t, Int64)
GUM_SCALAR_TYPE_OF(std::uint64_t, UInt64)
GUM_SCALAR_TYPE_OF(float, Float32)
GUM_SCALAR_TYPE_OF(double, Float64)
#undef GUM_SCALAR_TYPE_OF

/// Geometry of a uniform grid: number of points per axis, position of point (0,0,0), spacing.
struct ImageGeometry
{
  std::array<std::int64_t, 3> dimensions{ { 0, 0, 0 } };
  std::array<double, 3> origin{ { 0.0, 0.0, 0.0 } };
  std::array<double, 3> spacing{ { 1.0, 1.0, 1.0 } };

  /// Number of points, or -1 when a dimension is negative or the product overflows int64.
  std::int64_t NumberOfPoints() const
  {
    std::int64_t n = 1;
    for (std::int64_t d : this->dimensions)
    {
      if (d < 0)
      {
        return -1;
      }
      if (d != 0 && n > std::numeric_limits<std::int64_t>::max() / d)
      {
        return -1;
      }
      n *= d;
    }
    return n;
  }
  /// Number of axes with more than one point (0 for a single point, 2 for an image, 3 for a volume).
  int Dimensionality() const
  {
    int k = 0;
    for (std::int64_t d : this->dimensions)
    {
      k += d > 1 ? 1 : 0;
    }
    return k;
  }
  std::int64_t Index(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    return i + this->dimensions[0] * (j + this->dimensions[1] * k);
  }
};

/**
 * A read-only view of one component of a scalar point array on a uniform grid. The array holds
 * `numberOfValues` tuples of `numberOfComponents` values; the value of point p is
 * data[p * numberOfComponents + component]. Nothing is copied: the view is valid while the array
 * lives.
 */
template <typename T>
struct ImageGrid
{
  ImageGeometry geometry;
  const T* data = nullptr;
  std::int64_t numberOfTuples = 0; ///< tuples available in data (checked against the dimensions)
  int numberOfComponents = 1;
  int component = 0;

  T Value(std::int64_t p) const
  {
    return this->data[p * this->numberOfComponents + this->component];
  }
  const std::array<std::int64_t, 3>& Dimensions() const { return this->geometry.dimensions; }

  /// Checks the view: dimensions non-negative and not overflowing, enough tuples, component in range.
  Status Validate() const
  {
    const std::int64_t n = this->geometry.NumberOfPoints();
    const auto& d = this->geometry.dimensions;
    const std::string dims =
      std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
    if (n < 0)
    {
      return Status::Error("image dimensions " + dims + " are negative or their product overflows");
    }
    if (n == 0)
    {
      return Status::Error("the image is empty (dimensions " + dims + ")");
    }
    if (this->numberOfComponents < 1 || this->component < 0 ||
      this->component >= this->numberOfComponents)
    {
      return Status::Error("component " + std::to_string(this->component) + " is not in [0, " +
        std::to_string(this->numberOfComponents) + ")");
    }
    if (!this->data || this->numberOfTuples < n)
    {
      return Status::Error("the image dimensions " + dims + " need " + std::to_string(n) +
        " values but the array has " + std::to_string(this->numberOfTuples));
    }
    for (double s : this->geometry.spacing)
    {
      if (!(s > 0.0) || s != s)
      {
        return Status::Error("image spacing must be positive");
      }
    }
    return Status::Ok();
  }
};

/// An owning single-component image: the output of the downsampling and the generators.
template <typename T>
struct ImageBuffer
{
  ImageGeometry geometry;
  std::vector<T> values;

  /// A view of this buffer (valid while it lives and is not resized).
  ImageGrid<T> View() const
  {
    ImageGrid<T> g;
    g.geometry = this->geometry;
    g.data = this->values.data();
    g.numberOfTuples = std::int64_t(this->values.size());
    return g;
  }
};

/**
 * Calls f(T{}) with a value of the C++ type named by `type` (a generic lambda receives the type
 * as decltype of its argument). Returns what f returns.
 */
template <typename F>
auto DispatchScalarType(ScalarType type, F&& f) -> decltype(f(float{}))
{
  switch (type)
  {
    case ScalarType::Int8:
      return f(std::int8_t{});
    case ScalarType::UInt8:
      return f(std::uint8_t{});
    case ScalarType::Int16:
      return f(std::int16_t{});
    case ScalarType::UInt16:
      return f(std::uint16_t{});
    case ScalarType::Int32:
      return f(std::int32_t{});
    case ScalarType::UInt32:
      return f(std::uint32_t{});
    case ScalarType::Int64:
      return f(std::int64_t{});
    case ScalarType::UInt64:
      return f(std::uint64_t{});
    case ScalarType::Float32:
      return f(float{});
    case ScalarType::Float64:
      return f(double{});
  }
  return f(float{});
}

} // namespace gum

#endif
