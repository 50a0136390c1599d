// SPDX-License-Identifier: BSD-3-Clause
#include "gumTransferFunctionTableCache.h"

#include "gum/ProgressRange.h"

#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

namespace
{
/// The isosurfaces of the tables: colours resolved against `function` where unset; isovalues
/// that are not finite are left out.
std::vector<gum::Isosurface> ResolveIsosurfaces(
  const std::vector<gumTransferFunctionTableCache::Isosurface>& values,
  const gum::TransferFunction& function)
{
  std::vector<gum::Isosurface> isos;
  for (const gumTransferFunctionTableCache::Isosurface& iso : values)
  {
    gum::Isosurface s;
    s.value = iso.value;
    const glm::dvec3 tfColor = function.Color(iso.value);
    s.colorIncreasing =
      iso.color[0] >= 0.0 ? glm::dvec3(iso.color[0], iso.color[1], iso.color[2]) : tfColor;
    s.colorDecreasing = iso.backColor[0] >= 0.0
      ? glm::dvec3(iso.backColor[0], iso.backColor[1], iso.backColor[2])
      : s.colorIncreasing;
    s.opacity = iso.opacity;
    if (std::isfinite(s.value))
    {
      isos.push_back(s);
    }
  }
  return isos;
}

/// Same isovalues, colours and opacities (the tables depend on them, not only on the transfer
/// function, so a change needs a rebuild).
bool SameIsosurfaces(const std::vector<gum::Isosurface>& a, const std::vector<gum::Isosurface>& b)
{
  return std::equal(
    a.begin(), a.end(), b.begin(), b.end(), [](const gum::Isosurface& x, const gum::Isosurface& y) {
      return x.value == y.value && x.colorIncreasing == y.colorIncreasing &&
        x.colorDecreasing == y.colorDecreasing && x.opacity == y.opacity;
    });
}

bool SameConversion(
  const gumTransferFunctionAdapter::Options& a, const gumTransferFunctionAdapter::Options& b)
{
  return a.component == b.component && a.mapping == b.mapping &&
    a.maximumOpacity == b.maximumOpacity && a.tolerance == b.tolerance &&
    a.maximumDepth == b.maximumDepth;
}
} // namespace

bool gumTransferFunctionTableCache::Isosurface::operator==(const Isosurface& o) const
{
  // NaN equals NaN here: an isovalue the tables leave out must not rebuild them every frame
  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  return same(this->value, o.value) && same(this->opacity, o.opacity) &&
    std::equal(this->color, this->color + 3, o.color, same) &&
    std::equal(this->backColor, this->backColor + 3, o.backColor, same);
}

bool gumTransferFunctionTableCache::Key::operator==(const Key& o) const
{
  return this->scalarRange[0] == o.scalarRange[0] && this->scalarRange[1] == o.scalarRange[1] &&
    SameConversion(this->conversion, o.conversion) && this->mode == o.mode &&
    this->volumeTable == o.volumeTable && this->method == o.method &&
    this->scalarResolution == o.scalarResolution && this->lengthResolution == o.lengthResolution &&
    this->length == o.length && this->isosurfaceTable == o.isosurfaceTable &&
    this->isosurfaces == o.isosurfaces && this->localUpdates == o.localUpdates &&
    this->scalarAxis == o.scalarAxis && this->lengthAxis == o.lengthAxis &&
    this->errorSamples == o.errorSamples && this->errorLength == o.errorLength &&
    this->maximumTableWork == o.maximumTableWork;
}

void gumTransferFunctionTableCache::Invalidate()
{
  this->Valid = false;
}

gumTransferFunctionTableCache::Result gumTransferFunctionTableCache::Update(
  vtkVolumeProperty* property, const Key& key, gum::ProgressVisitor* progress)
{
  Result result;
  const bool sameKey = this->Valid && key == this->Current;
  if (sameKey && property == this->Property && property &&
    property->GetMTime() == this->PropertyTime)
  {
    return result;
  }
  result.propertyChecked = true;
  this->Valid = false;
  this->Property = property;
  this->PropertyTime = property ? property->GetMTime() : 0;
  gum::TransferFunction function;
  if (!gumTransferFunctionAdapter::Convert(property, key.scalarRange, key.conversion, function,
        result.error, &result.warning, &result.report))
  {
    result.ok = false;
    result.stage = Stage::Conversion;
    return result;
  }
  if (key.volumeTable && key.lengthResolution > 1 && key.maximumTableWork > 0.0)
  {
    // issue 14 item 5: refused before any entry is computed (100 k points took minutes)
    const double entries =
      double(key.scalarResolution) * double(key.scalarResolution) * double(key.lengthResolution);
    const double most = std::max(64.0, std::floor(key.maximumTableWork / entries));
    const std::size_t points = function.Breakpoints().size();
    if (double(points) > most)
    {
      result.ok = false;
      result.stage = Stage::VolumeTable;
      result.error = "the transfer function has " + std::to_string(points) +
        " control points; a 3D table of " + std::to_string(key.scalarResolution) + " x " +
        std::to_string(key.scalarResolution) + " x " + std::to_string(key.lengthResolution) +
        " entries integrates each across the points it crosses and takes at most " +
        std::to_string(std::int64_t(most)) +
        " (about 8 s to build); use fewer points, a smaller table, or the EXACT mode";
      return result;
    }
  }
  const std::vector<gum::Isosurface> isos = ResolveIsosurfaces(key.isosurfaces, function);
  for (std::size_t k = 0; k < key.isosurfaces.size(); ++k)
  {
    // issue 14: NaN and Inf isovalues were left out without a word
    if (!std::isfinite(key.isosurfaces[k].value))
    {
      const double v = key.isosurfaces[k].value;
      result.warning += std::string(result.warning.empty() ? "" : "; ") + "isovalue " +
        std::to_string(k) + " (" +
        (std::isnan(v) ? "nan"
            : v > 0    ? "inf"
                       : "-inf") +
        ") is not finite and is ignored";
    }
  }
  const bool sameIsos = sameKey && SameIsosurfaces(isos, this->Isos);
  // same key and the same isosurfaces: compare the functions; an unchanged one keeps the
  // tables, a sub-range edit updates the entries it reaches, anything else rebuilds
  bool differ = true;
  double low = 0.0, high = 0.0;
  if (sameIsos)
  {
    gum::ChangedScalarRange(this->Function, function, differ, low, high);
  }
  this->Function = function;
  if (sameIsos && !differ)
  {
    this->Valid = true; // e.g. a volume-property edit that leaves the function alone
    return result;
  }
  if (sameIsos && key.localUpdates && (low > key.scalarRange[0] || high < key.scalarRange[1]))
  {
    this->UpdateLocally(progress, low, high, result);
  }
  else
  {
    this->Isos = isos;
    this->Rebuild(key, progress, result);
  }
  if (result.ok)
  {
    this->Current = key;
    this->Valid = true;
    ++this->Version;
  }
  return result;
}

void gumTransferFunctionTableCache::UpdateLocally(
  gum::ProgressVisitor* progress, double low, double high, Result& result)
{
  std::int64_t updated = 0, total = 0;
  bool isoTableChanged = false, full = false;
  for (gum::PreIntegrationTable* table : { &this->Volume, &this->Iso })
  {
    if (table->IsEmpty())
    {
      continue;
    }
    gum::TableUpdateReport report;
    gum::Status st = gum::UpdatePreIntegrationTable(this->Function, *table, progress, &report);
    if (!st.HasResult())
    {
      result.ok = false;
      result.stage = Stage::Update;
      result.error = st.message;
      *table = gum::PreIntegrationTable();
      return;
    }
    updated += report.updatedEntries;
    total += report.totalEntries;
    full = full || report.full;
    isoTableChanged = isoTableChanged || (table == &this->Iso && report.updatedEntries > 0);
  }
  result.change = full ? Change::Rebuilt : Change::Updated;
  result.updatedFraction = total > 0 ? double(updated) / double(total) : 0.0;
  // the nodes the update reached (gum::UpdatePreIntegrationTable rewrites an entry when
  // max(s_f, s_b) >= low and min(s_f, s_b) <= high): for a partial upload
  result.volumeOnly = !full && !isoTableChanged && !this->Volume.IsEmpty();
  result.updatedLow = this->Volume.ScalarResolution();
  result.updatedHigh = -1;
  for (int i = 0; i < this->Volume.ScalarResolution(); ++i)
  {
    const double s = this->Volume.ScalarAt(i);
    if (s >= low && i < result.updatedLow)
    {
      result.updatedLow = i;
    }
    if (s <= high)
    {
      result.updatedHigh = i;
    }
  }
}

bool gumTransferFunctionTableCache::Rebuild(
  const Key& key, gum::ProgressVisitor* progress, Result& result)
{
  gum::PreIntegrationTableOptions vo;
  vo.method = key.method;
  vo.scalarMin = key.scalarRange[0];
  vo.scalarMax = key.scalarRange[1];
  vo.scalarResolution = key.scalarResolution;
  vo.lengthResolution = key.lengthResolution;
  vo.length = key.length;
  vo.isosurfaces = this->Isos;
  vo.scalarAxis = key.scalarAxis;
  vo.lengthAxis = key.lengthAxis;
  vo.errorSamples = key.errorSamples;
  vo.errorLength = key.errorLength;
  this->Volume = gum::PreIntegrationTable();
  this->Iso = gum::PreIntegrationTable();
  // one rising fraction over both tables: the volume table first, the isosurface table after
  gum::ProgressRange volumePart(progress, 0.0, key.isosurfaceTable ? 0.8 : 1.0);
  gum::ProgressRange isoPart(progress, key.volumeTable ? 0.8 : 0.0, 1.0);
  const auto build = [&](const gum::PreIntegrationTableOptions& options,
                       gum::PreIntegrationTable& table, Stage stage, gum::ProgressRange& part) {
    gum::Status st = gum::BuildPreIntegrationTable(this->Function, options, table, part.Get());
    if (!st.HasResult())
    {
      result.ok = false;
      result.stage = stage;
      result.error = st.message;
      table = gum::PreIntegrationTable();
    }
    return st.HasResult();
  };
  if (key.volumeTable && !build(vo, this->Volume, Stage::VolumeTable, volumePart))
  {
    return false;
  }
  if (key.isosurfaceTable)
  {
    gum::PreIntegrationTableOptions io = vo;
    io.method = gum::PreIntegrationMethod::Isosurfaces;
    io.lengthResolution = 1;
    io.lengthAxis = gum::LengthAxis::Uniform;
    io.errorSamples = 0;
    if (!build(io, this->Iso, Stage::IsosurfaceTable, isoPart))
    {
      return false;
    }
  }
  result.change = Change::Rebuilt;
  result.updatedFraction = 1.0;
  return true;
}
