// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumTransferFunctionTableCache
 * @brief vtkVolumeProperty -> gum::TransferFunction -> pre-integration tables, cached and
 * updated locally: the one cache every gum renderer uses for its tables (C++ only, not wrapped).
 *
 * A renderer fills a Key with everything its tables depend on besides the transfer function's
 * nodes (scalar range, conversion options such as the opacity mapping, its mode, the table
 * method, sizes and length, the isosurfaces) and calls Update() once per frame. Update():
 *  - does nothing when the key and the property (pointer and MTime) are those of the last
 *    successful call;
 *  - otherwise converts the property (gumTransferFunctionAdapter) and compares the function with
 *    the tables' one (gum::ChangedScalarRange): the same function keeps the tables (e.g. an edit
 *    of the shading); with the same key, an edit confined to a strict sub-range of the scalar
 *    range updates only the entries it reaches (thesis §2.5.2, gum::UpdatePreIntegrationTable,
 *    bit for bit a rebuild); anything else rebuilds.
 * Tables: the volume table (Key::volumeTable; method Key::method, e.g. Exact3D, LinearLength2D,
 * IsoStoppedVolume) and, with Key::isosurfaceTable, the flat-isosurface table of the same
 * range (method Isosurfaces, one length). Both get the isosurfaces with colours resolved against
 * the transfer function (an Isosurface colour < 0 takes the function's colour at its value).
 * GetVersion() counts the changes of the tables, so a device knows when to upload; a local
 * update reports the node range it rewrote (Result::updatedLow, updatedHigh) for a partial
 * upload. Invalidate() forces a rebuild on the next Update() (e.g. new data).
 *
 * Errors (Result::ok false, with the stage and the message): the tables are dropped and the
 * next Update() starts again.
 */
#ifndef gumTransferFunctionTableCache_h
#define gumTransferFunctionTableCache_h

#include "gumRenderingVolumeModule.h"

#include "gumTransferFunctionAdapter.h"

#include "gum/PreIntegrationTable.h"
#include "gum/TransferFunction.h"

#include <vtkType.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkVolumeProperty;
namespace gum
{
class ProgressVisitor;
}

class GUMRENDERINGVOLUME_EXPORT gumTransferFunctionTableCache
{
public:
  /// An isosurface of the tables as a user sets it.
  struct Isosurface
  {
    double value = 0.0;
    double color[3] = { -1.0, -1.0, -1.0 };     ///< < 0: from the colour transfer function
    double backColor[3] = { -1.0, -1.0, -1.0 }; ///< < 0: the front colour
    double opacity = 1.0;
    bool operator==(const Isosurface& o) const;
  };

  /// Everything the tables depend on besides the transfer function's nodes. A change of any
  /// field rebuilds the tables.
  struct Key
  {
    double scalarRange[2] = { 0.0, 1.0 };           ///< finite, [0] < [1]
    gumTransferFunctionAdapter::Options conversion; ///< component, opacity mapping, ...
    int mode = 0;            ///< the renderer's mode (tables of different modes are never shared)
    bool volumeTable = true; ///< build the volume table
    gum::PreIntegrationMethod method = gum::PreIntegrationMethod::Exact3D;
    int scalarResolution = 128;
    int lengthResolution = 64;
    double length = 1.0; ///< largest length (3D), constant length (2D), l_bar (LinearLength2D)
    bool isosurfaceTable = false; ///< also the flat-isosurface table
    std::vector<Isosurface> isosurfaces;
    bool localUpdates = true; ///< false: a changed function always rebuilds
    /// The volume table's axes (gum::PreIntegrationTableOptions; the isosurface table keeps a
    /// uniform length axis) and its error estimate (samples 0: none; lengths up to errorLength).
    gum::ScalarAxis scalarAxis = gum::ScalarAxis::Uniform;
    gum::LengthAxis lengthAxis = gum::LengthAxis::Uniform;
    int errorSamples = 0;
    double errorLength = 0.0;
    /// Bound on a 3D volume table's cost (issue 14 item 5): each of its scalarResolution^2 x
    /// lengthResolution entries integrates across the control points its segment crosses, so
    /// the build takes about 1.9 ns x entries x control points (THESIS_PT, 128^2 x 64: 2 ms per
    /// point). A function with more points than maximumTableWork / entries (at least 64) is an
    /// error (Stage::VolumeTable) before anything is built; 0: no bound.
    double maximumTableWork = 0.0;
    bool operator==(const Key& o) const;
    bool operator!=(const Key& o) const { return !(*this == o); }
  };

  enum class Change
  {
    None,    ///< the tables are those of the last call
    Updated, ///< a local update (some entries rewritten)
    Rebuilt  ///< every entry computed
  };
  enum class Stage
  {
    None,
    Conversion,     ///< the property could not be converted
    Update,         ///< a local update failed
    VolumeTable,    ///< building the volume table failed
    IsosurfaceTable ///< building the isosurface table failed
  };

  struct Result
  {
    bool ok = true;
    Stage stage = Stage::None; ///< where it failed
    std::string error;         ///< the failure's message (without the stage)
    std::string warning;       ///< what the conversion ignored or approximated
    /// The conversion's node counts (when propertyChecked): e.g. the points a colour space
    /// other than RGB added (statistics, not a warning).
    gumTransferFunctionAdapter::Report report;
    Change change = Change::None;
    bool propertyChecked = false; ///< the property was converted (it or the key changed)
    /// Updated: the entries recomputed over all entries of the tables; Rebuilt: 1.
    double updatedFraction = 0.0;
    /// Updated: the isosurface table is unchanged and the volume table's rewritten entries
    /// are those (front f, back b) with f <= updatedHigh and b >= updatedLow, or b <= updatedHigh
    /// and f >= updatedLow (node indices): a device may upload those two boxes only.
    bool volumeOnly = false;
    int updatedLow = 0;
    int updatedHigh = -1;
  };

  /// Brings the tables up to date with `property` and `key` (see the class documentation).
  Result Update(
    vtkVolumeProperty* property, const Key& key, gum::ProgressVisitor* progress = nullptr);

  /// The next Update() rebuilds.
  void Invalidate();

  const gum::TransferFunction& GetFunction() const { return this->Function; }
  const gum::PreIntegrationTable& GetVolumeTable() const { return this->Volume; }
  const gum::PreIntegrationTable& GetIsosurfaceTable() const { return this->Iso; }
  /// The isosurfaces of the tables with their colours resolved.
  const std::vector<gum::Isosurface>& GetIsosurfaces() const { return this->Isos; }
  /// Changes of the tables so far (each Updated or Rebuilt result adds one).
  std::uint64_t GetVersion() const { return this->Version; }
  /// Whether the tables match the key of the last call (no failure since).
  bool IsValid() const { return this->Valid; }

private:
  bool Rebuild(const Key& key, gum::ProgressVisitor* progress, Result& result);
  void UpdateLocally(gum::ProgressVisitor* progress, double low, double high, Result& result);

  Key Current;
  bool Valid = false;
  vtkVolumeProperty* Property = nullptr;
  vtkMTimeType PropertyTime = 0;
  gum::TransferFunction Function;
  gum::PreIntegrationTable Volume;
  gum::PreIntegrationTable Iso;
  std::vector<gum::Isosurface> Isos;
  std::uint64_t Version = 0;
};

#endif
