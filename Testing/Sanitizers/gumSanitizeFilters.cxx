// SPDX-License-Identifier: BSD-3-Clause
// gumSanitizeFilters: gum's VTK filters on bad input, built with AddressSanitizer +
// UndefinedBehaviorSanitizer (issue 14 item 3; test Sanitizers.Filters, built and run by
// Testing/Sanitizers/RunSanitizers.cmake in build/sanitizers). Every file of the fuzz corpus
// (Testing/Data/FuzzCorpus) and the in-memory bad-input cases of the Python tests (malformed
// cells, arrays of the wrong length, non-tetrahedral cells, NaN coordinates and scalars, 32-bit
// connectivity, float points, multi-component scalars, images and poly data) go through
//   gumTetrahedralize, gumCleanTetrahedra, gumMeshProperties, gumConvexify, gumEdgeCollapse
//   (on the input and on the convexified mesh), gumVisibilitySortFilter, gumReferenceRenderer
// and each output is checked: an error leaves an empty output; a success leaves point ids in
// range, array lengths that match, finite pixels with alpha in [0, 1]; a case with a known
// message gets it. The sanitizers (halt_on_error, detect_leaks) turn any memory error, leak or
// undefined behaviour into a failure; every failure is printed as "FAIL <case> <filter>: ...".
//
//   usage: gumSanitizeFilters [--corpus DIR] [--verbose]
//          gumSanitizeFilters --negative-control overflow|leak|undefined
// The negative controls commit, on purpose, one error of each kind in gum's instrumented code,
// which the sanitizers must report (the tests Sanitizers.Filters.Control*): a VTK_TETRA of 3
// ids given to the core without the adapter's check (the read past the connectivity of issue
// 14, now in gum::TetMesh::Validate), a leaked filter, a signed overflow.
#include "gumCleanTetrahedra.h"
#include "gumConvexify.h"
#include "gumEdgeCollapse.h"
#include "gumMeshProperties.h"
#include "gumReferenceRenderer.h"
#include "gumTetrahedralize.h"
#include "gumVisibilitySortFilter.h"

#include "gum/TetMesh.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{

bool Verbose = false;
int Failures = 0;

struct Case
{
  std::string name;
  vtkSmartPointer<vtkDataObject> data;
  /// the error every tetrahedral filter must give ("" when none is known); gumTetrahedralize is
  /// checked against `tetrahedralizeError` instead
  std::string error;
  std::string tetrahedralizeError;
  /// corpus cases: gumCleanTetrahedra fails exactly when an id is out of range or a
  /// coordinate is not finite (the fuzz test's contract)
  bool knowCleanOutcome = false;
  bool cleanMustFail = false;
};

void Fail(const Case& c, const std::string& filter, const std::string& what)
{
  std::printf("FAIL %s %s: %s\n", c.name.c_str(), filter.c_str(), what.c_str());
  ++Failures;
}

/// Collects the error and warning texts of one algorithm.
struct Messages
{
  std::vector<std::string> errors, warnings;
  static void Catch(vtkObject*, unsigned long event, void* client, void* call)
  {
    auto* self = static_cast<Messages*>(client);
    const std::string text = call ? static_cast<const char*>(call) : "";
    (event == vtkCommand::ErrorEvent ? self->errors : self->warnings).push_back(text);
  }
  bool Has(const std::string& phrase) const
  {
    return std::any_of(errors.begin(), errors.end(),
      [&](const std::string& e) { return e.find(phrase) != std::string::npos; });
  }
};

// ---- output contracts -------------------------------------------------------------------------
/// Point ids in range, array lengths matching the points and cells, finite point coordinates
/// where the input's are finite.
std::string CheckGrid(vtkUnstructuredGrid* g)
{
  const vtkIdType np = g->GetNumberOfPoints();
  const vtkIdType nc = g->GetNumberOfCells();
  vtkCellArray* cells = g->GetCells();
  if (nc > 0 && !cells)
  {
    return "cells without a cell array";
  }
  for (vtkIdType c = 0; c < nc; ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCellAtId(c, n, ids);
    if (g->GetCellType(c) == VTK_TETRA && n != 4)
    {
      return "cell " + std::to_string(c) + " is a VTK_TETRA with " + std::to_string(n) + " ids";
    }
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= np)
      {
        return "cell " + std::to_string(c) + " refers to point " + std::to_string(ids[k]) + " of " +
          std::to_string(np);
      }
    }
  }
  for (int a = 0; a < g->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = g->GetPointData()->GetAbstractArray(a);
    if (array->GetNumberOfTuples() != np)
    {
      return std::string("point array ") + (array->GetName() ? array->GetName() : "?") + " has " +
        std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(np) +
        " points";
    }
  }
  for (int a = 0; a < g->GetCellData()->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = g->GetCellData()->GetAbstractArray(a);
    if (array->GetNumberOfTuples() != nc)
    {
      return std::string("cell array ") + (array->GetName() ? array->GetName() : "?") + " has " +
        std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(nc) + " cells";
    }
  }
  return "";
}

/// Finite premultiplied RGBA with alpha and colour in [0, 1] (colour at most alpha).
std::string CheckImage(vtkImageData* image, int width, int height)
{
  vtkDataArray* rgba = image->GetPointData()->GetArray("gumRGBA");
  if (!rgba || rgba->GetNumberOfComponents() != 4 ||
    rgba->GetNumberOfTuples() != vtkIdType(width) * height)
  {
    return "no gumRGBA array of " + std::to_string(width) + " x " + std::to_string(height);
  }
  for (vtkIdType p = 0; p < rgba->GetNumberOfTuples(); ++p)
  {
    const double alpha = rgba->GetComponent(p, 3);
    for (int k = 0; k < 4; ++k)
    {
      const double v = rgba->GetComponent(p, k);
      if (!std::isfinite(v) || v < -1e-6 || v > alpha + 1e-6 || alpha > 1.0 + 1e-6)
      {
        return "pixel " + std::to_string(p) + " component " + std::to_string(k) + " is " +
          std::to_string(v) + " (alpha " + std::to_string(alpha) + ")";
      }
    }
  }
  return "";
}

/// Runs `filter` on `input` and checks its output; returns the output (null after an error).
vtkSmartPointer<vtkDataObject> Run(const Case& c, vtkAlgorithm* filter, vtkDataObject* input,
  const std::string& expectedError, int width = 0, int height = 0)
{
  const std::string name = filter->GetClassName();
  Messages messages;
  vtkNew<vtkCallbackCommand> catcher;
  catcher->SetCallback(&Messages::Catch);
  catcher->SetClientData(&messages);
  filter->AddObserver(vtkCommand::ErrorEvent, catcher);
  filter->AddObserver(vtkCommand::WarningEvent, catcher);
  filter->SetInputDataObject(0, input);
  filter->Update();
  vtkDataObject* output = filter->GetOutputDataObject(0);
  if (Verbose)
  {
    std::printf("  %-26s %zu errors%s%s\n", name.c_str(), messages.errors.size(),
      messages.errors.empty() ? "" : ": ",
      messages.errors.empty() ? "" : messages.errors[0].substr(0, 160).c_str());
  }
  if (!output)
  {
    Fail(c, name, "no output object");
    return nullptr;
  }
  if (!expectedError.empty() && !messages.Has(expectedError))
  {
    Fail(c, name,
      "expected the error '" + expectedError + "', got " +
        (messages.errors.empty() ? std::string("none") : "'" + messages.errors[0] + "'"));
  }
  auto* grid = vtkUnstructuredGrid::SafeDownCast(output);
  auto* image = vtkImageData::SafeDownCast(output);
  if (!messages.errors.empty())
  {
    // a defined, empty output
    if (grid && (grid->GetNumberOfCells() != 0 || grid->GetNumberOfPoints() != 0))
    {
      Fail(c, name,
        "an error, but the output has " + std::to_string(grid->GetNumberOfCells()) + " cells and " +
          std::to_string(grid->GetNumberOfPoints()) + " points");
    }
    // images: none, or a transparent one (gumReferenceRenderer's image is allocated, cleared
    // to transparent black, before the input is looked at)
    vtkDataArray* rgba = image ? image->GetPointData()->GetArray("gumRGBA") : nullptr;
    for (vtkIdType v = 0; rgba && v < rgba->GetNumberOfValues(); ++v)
    {
      if (rgba->GetVariantValue(v).ToDouble() != 0.0)
      {
        Fail(c, name, "an error, but a non-transparent image came out");
        break;
      }
    }
    return nullptr;
  }
  std::string broken;
  if (grid)
  {
    broken = CheckGrid(grid);
  }
  else if (image)
  {
    broken = CheckImage(image, width, height);
  }
  else
  {
    broken = std::string("unexpected output type ") + output->GetClassName();
  }
  if (!broken.empty())
  {
    Fail(c, name, broken);
    return nullptr;
  }
  vtkSmartPointer<vtkDataObject> kept;
  kept.TakeReference(output->NewInstance());
  kept->ShallowCopy(output);
  return kept;
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty()
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.4, 1.0);
  color->AddRGBPoint(1.0, 1.0, 0.6, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.1);
  opacity->AddPoint(1.0, 0.8);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  return property;
}

/// Every filter on one case.
void RunCase(const Case& c)
{
  if (Verbose)
  {
    std::printf("%s\n", c.name.c_str());
  }
  {
    vtkNew<gumTetrahedralize> tetrahedralize;
    Run(c, tetrahedralize, c.data, c.tetrahedralizeError);
  }
  if (!vtkUnstructuredGrid::SafeDownCast(c.data))
  {
    return; // images and poly data: only gumTetrahedralize takes them
  }
  {
    vtkNew<gumCleanTetrahedra> clean;
    const bool ok = Run(c, clean, c.data, c.error) != nullptr;
    if (c.knowCleanOutcome && ok == c.cleanMustFail)
    {
      Fail(c, "gumCleanTetrahedra",
        c.cleanMustFail ? "ids out of range or a non-finite coordinate were not an error"
                        : "an error on a mesh with ids in range and finite coordinates");
    }
  }
  {
    vtkNew<gumMeshProperties> properties;
    Run(c, properties, c.data, c.error);
  }
  vtkSmartPointer<vtkDataObject> convexified;
  {
    vtkNew<gumConvexify> convexify;
    convexify->SetTimeLimit(20.0);
    convexify->SetMemoryLimit(1024.0);
    convexified = Run(c, convexify, c.data, c.error);
  }
  {
    vtkNew<gumEdgeCollapse> collapse;
    collapse->SetTargetReduction(0.5);
    Run(c, collapse, c.data, c.error);
  }
  if (convexified)
  {
    vtkNew<gumEdgeCollapse> collapse;
    collapse->SetTargetReduction(0.5);
    Run(c, collapse, convexified, "");
  }
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.3, 0.4, 5.0);
  camera->SetFocalPoint(0.3, 0.3, 0.3);
  {
    vtkNew<gumVisibilitySortFilter> sort;
    sort->SetCamera(camera);
    Run(c, sort, c.data, c.error);
  }
  {
    vtkNew<gumReferenceRenderer> reference;
    reference->SetVolumeProperty(MakeProperty());
    reference->SetCamera(camera);
    reference->SetSize(12, 10);
    Run(c, reference, c.data, c.error, 12, 10);
  }
}

// ---- the cases --------------------------------------------------------------------------------
/// UNIT's five points and the cells, of any point count, as VTK_TETRA (Testing/Python's grids).
vtkSmartPointer<vtkUnstructuredGrid> Grid(const std::vector<std::vector<vtkIdType>>& cells,
  bool scalars = true, int pointType = VTK_DOUBLE, bool storage32 = false)
{
  static const double unit[5][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 1, 1 } };
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(pointType);
  for (const auto& p : unit)
  {
    points->InsertNextPoint(p);
  }
  g->SetPoints(points);
  vtkNew<vtkCellArray> array;
  if (storage32)
  {
    array->Use32BitStorage();
  }
  for (const auto& ids : cells)
  {
    array->InsertNextCell(vtkIdType(ids.size()), ids.data());
  }
  g->SetCells(VTK_TETRA, array);
  if (scalars)
  {
    vtkNew<vtkDoubleArray> s;
    s->SetName("s");
    for (int p = 0; p < 5; ++p)
    {
      s->InsertNextValue(0.25 * p);
    }
    g->GetPointData()->SetScalars(s);
  }
  return g;
}

std::vector<Case> InMemoryCases()
{
  const std::vector<std::vector<vtkIdType>> two = { { 0, 1, 2, 3 }, { 4, 1, 3, 2 } };
  std::vector<Case> cases;
  auto add = [&](const std::string& name, vtkDataObject* data, const std::string& error,
               const std::string& tetrahedralizeError = "") {
    Case c;
    c.name = name;
    c.data = data;
    c.error = error;
    c.tetrahedralizeError = tetrahedralizeError;
    cases.push_back(c);
  };
  add("valid-two-tets", Grid(two), "");
  add("float-points-32-bit-ids", Grid(two, true, VTK_FLOAT, true), "");
  add("empty-grid", vtkSmartPointer<vtkUnstructuredGrid>::New(), "");
  add("points-without-cells", Grid({}), "");
  add("tetra-with-0-ids", Grid({ {} }), "cell 0 is a VTK_TETRA with 0 point ids");
  add("tetra-with-3-ids", Grid({ two[0], two[1], { 0, 1, 2 } }),
    "cell 2 is a VTK_TETRA with 3 point ids");
  add("tetra-with-5-ids", Grid({ two[0], { 0, 1, 2, 3, 4 } }),
    "cell 1 is a VTK_TETRA with 5 point ids");
  add("id-out-of-range", Grid({ two[0], { 4, 1, 3, 9 } }), "refers to point");
  add("negative-id", Grid({ two[0], { 4, -1, 3, 2 } }), "refers to point");
  {
    auto g = Grid(two, false);
    vtkNew<vtkDoubleArray> s;
    s->SetName("s");
    for (int p = 0; p < 3; ++p)
    {
      s->InsertNextValue(p);
    }
    g->GetPointData()->SetScalars(s);
    add("point-scalars-of-3-tuples", g, "point array 's' has 3 tuples, but the grid has 5 points",
      "point array 's' has 3 tuples, but the grid has 5 points");
  }
  {
    auto g = Grid(two);
    vtkNew<vtkUnsignedCharArray> flags;
    flags->SetName("Imaginary");
    flags->InsertNextValue(0);
    g->GetCellData()->AddArray(flags);
    add("imaginary-array-of-1-tuple", g,
      "cell array 'Imaginary' has 1 tuples, but the grid has 2 cells",
      "cell array 'Imaginary' has 1 tuples, but the grid has 2 cells");
  }
  {
    auto g = Grid(two);
    g->InsertNextCell(VTK_TRIANGLE, 3, std::vector<vtkIdType>{ 0, 1, 2 }.data());
    add("non-tetrahedral-cell", g, "not tetrahedra");
  }
  {
    auto g = Grid(two);
    g->GetPoints()->SetPoint(4, std::nan(""), 1.0, 1.0);
    add("nan-coordinate", g, "");
  }
  {
    auto g = Grid(two);
    vtkDataArray* s = g->GetPointData()->GetScalars();
    s->SetComponent(0, 0, std::nan(""));
    s->SetComponent(2, 0, HUGE_VAL);
    s->SetComponent(3, 0, -HUGE_VAL);
    add("nan-inf-scalars", g, "");
  }
  {
    auto g = Grid(two, false);
    vtkNew<vtkFloatArray> v;
    v->SetName("v");
    v->SetNumberOfComponents(3);
    for (int p = 0; p < 5; ++p)
    {
      v->InsertNextTuple3(p, -p, 2.0 * p);
    }
    g->GetPointData()->SetScalars(v);
    add("3-component-scalars", g, "");
  }
  {
    auto g = Grid(two, false);
    vtkNew<vtkDoubleArray> cs;
    cs->SetName("c");
    cs->InsertNextValue(1.0);
    cs->InsertNextValue(2.0);
    g->GetCellData()->SetScalars(cs);
    add("cell-scalars-only", g, "");
  }
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(3, 3, 3);
    image->AllocateScalars(VTK_FLOAT, 1);
    add("image-3x3x3", image, "");
    auto flat = vtkSmartPointer<vtkImageData>::New();
    flat->SetDimensions(4, 4, 1);
    add("image-4x4x1", flat, "", "at least 2 points in every direction");
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    poly->SetPoints(points);
    poly->AllocateEstimate(1, 1);
    const vtkIdType vertex = 0;
    poly->InsertNextCell(VTK_VERTEX, 1, &vertex);
    add("poly-data", poly, "", "Unsupported input type vtkPolyData");
  }
  return cases;
}

/// A corpus file (gumFuzz's format: "points N", N lines "x y z s", "cells M", M lines of 4
/// ids, '#' comments) as an unstructured grid, ids copied as they are (out of range too).
bool ReadCorpusFile(const std::string& path, Case& c)
{
  std::ifstream in(path);
  std::vector<double> xyz, scalars;
  std::vector<vtkIdType> ids;
  std::string line, word;
  long count = 0;
  auto next = [&](std::istringstream& s) {
    while (std::getline(in, line))
    {
      if (!line.empty() && line[0] != '#')
      {
        s.clear();
        s.str(line);
        return true;
      }
    }
    return false;
  };
  auto number = [](const std::string& w) { return std::strtod(w.c_str(), nullptr); };
  std::istringstream s;
  while (next(s))
  {
    s >> word >> count;
    for (long i = 0; i < count; ++i)
    {
      std::istringstream row;
      if (!next(row))
      {
        return false;
      }
      if (word == "points")
      {
        std::string x, y, z, v;
        row >> x >> y >> z >> v;
        xyz.insert(xyz.end(), { number(x), number(y), number(z) });
        scalars.push_back(number(v));
      }
      else if (word == "cells")
      {
        long long a, b, d, e;
        if (!(row >> a >> b >> d >> e))
        {
          return false;
        }
        ids.insert(ids.end(), { vtkIdType(a), vtkIdType(b), vtkIdType(d), vtkIdType(e) });
      }
      else
      {
        return false;
      }
    }
  }
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> s1;
  s1->SetName("s");
  bool finite = true;
  for (std::size_t p = 0; p < scalars.size(); ++p)
  {
    points->InsertNextPoint(&xyz[3 * p]);
    s1->InsertNextValue(scalars[p]);
    finite = finite && std::isfinite(xyz[3 * p]) && std::isfinite(xyz[3 * p + 1]) &&
      std::isfinite(xyz[3 * p + 2]);
  }
  g->SetPoints(points);
  g->GetPointData()->SetScalars(s1);
  vtkNew<vtkCellArray> cells;
  bool inRange = true;
  for (std::size_t t = 0; 4 * t < ids.size(); ++t)
  {
    cells->InsertNextCell(4, &ids[4 * t]);
    for (int k = 0; k < 4; ++k)
    {
      inRange = inRange && ids[4 * t + k] >= 0 && ids[4 * t + k] < vtkIdType(scalars.size());
    }
  }
  g->SetCells(VTK_TETRA, cells);
  c.name = path.substr(path.find_last_of('/') + 1);
  c.data = g;
  c.knowCleanOutcome = !ids.empty();
  c.cleanMustFail = !inRange || !finite;
  return true;
}

std::vector<std::string> CorpusFiles(const std::string& dir)
{
  std::vector<std::string> files;
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string name = e->d_name;
      if (name.size() > 4 && name.compare(name.size() - 4, 4, ".txt") == 0)
      {
        files.push_back(dir + "/" + name);
      }
    }
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// ---- negative controls ------------------------------------------------------------------------
int NegativeControl(const std::string& kind)
{
  if (kind == "overflow")
  {
    // issue 14's read past the connectivity: a VTK_TETRA of 3 ids viewed as 4 without the
    // adapter's check; gum::TetMesh::Validate reads the 4th id past the end of the array
    auto* ids = static_cast<std::int64_t*>(std::malloc(3 * sizeof(std::int64_t)));
    ids[0] = 0;
    ids[1] = 1;
    ids[2] = 2;
    const double xyz[12] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    gum::TetMesh mesh(gum::PointView(xyz, 4), gum::TetView(ids, 1));
    const gum::Status status = mesh.Validate();
    std::printf("not caught: Validate said '%s'\n", status.message.c_str());
    std::free(ids);
    return 1;
  }
  if (kind == "leak")
  {
    gumCleanTetrahedra* leaked = gumCleanTetrahedra::New(); // never deleted
    std::printf("leaking a %s\n", leaked->GetClassName());
    return 0; // LeakSanitizer reports at exit
  }
  if (kind == "undefined")
  {
    volatile int big = INT_MAX;
    const int sum = big + 1;
    std::printf("not caught: %d\n", sum);
    return 1;
  }
  std::fprintf(stderr, "unknown negative control '%s' (overflow, leak, undefined)\n", kind.c_str());
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
  std::string corpus;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--corpus" && a + 1 < argc)
    {
      corpus = argv[++a];
    }
    else if (arg == "--verbose")
    {
      Verbose = true;
    }
    else if (arg == "--negative-control" && a + 1 < argc)
    {
      return NegativeControl(argv[++a]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: gumSanitizeFilters [--corpus DIR] [--verbose]\n"
        "       gumSanitizeFilters --negative-control overflow|leak|undefined\n");
      return 2;
    }
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // a sanitizer report follows the case it is in
  // the executives' "returned failure" lines go to a string, not to the test's log (VTK 9.2
  // prints them through vtkLogger too)
  vtkNew<vtkStringOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  std::vector<Case> cases = InMemoryCases();
  const std::size_t inMemory = cases.size();
  if (!corpus.empty())
  {
    const std::vector<std::string> files = CorpusFiles(corpus);
    if (files.empty())
    {
      std::printf("FAIL: no corpus files in %s\n", corpus.c_str());
      return 1;
    }
    for (const std::string& f : files)
    {
      Case c;
      if (!ReadCorpusFile(f, c))
      {
        std::printf("FAIL %s: cannot read\n", f.c_str());
        ++Failures;
        continue;
      }
      cases.push_back(c);
    }
  }
  for (const Case& c : cases)
  {
    RunCase(c);
  }
  vtkOutputWindow::SetInstance(nullptr);
  std::printf("gumSanitizeFilters: %zu cases (%zu in memory, %zu corpus files) through 8 filter "
              "runs each, %d failures\n",
    cases.size(), inMemory, cases.size() - inMemory, Failures);
  return Failures == 0 ? 0 : 1;
}
