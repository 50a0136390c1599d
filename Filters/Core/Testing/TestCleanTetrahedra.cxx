// SPDX-License-Identifier: BSD-3-Clause
#include "TestMeshes.h"

#include "gum/CleanTetrahedra.h"
#include "gum/Predicates.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace gum;

TEST(CleanTetrahedra, NormalisedVolume)
{
  const double s = 1.0 / std::sqrt(2.0);
  // regular tetrahedron on alternate cube corners
  EXPECT_NEAR(NormalisedVolume({ 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 }), 1.0, 1e-12);
  EXPECT_NEAR(NormalisedVolume({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.3, 0.3, 0 }), 0.0, 0.0);
  EXPECT_GT(NormalisedVolume({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }), 0.5 * s);
}

TEST(CleanTetrahedra, CleanMeshIsUnchanged)
{
  TetMeshData d = test::Block(4, 3, 3);
  CleanResult r;
  ASSERT_TRUE(CleanTetrahedra(d.View(), CleanOptions(), r).IsOk());
  EXPECT_EQ(r.NumberOfCells(), d.NumberOfCells());
  EXPECT_EQ(Index(r.pointMap.size()), d.NumberOfPoints());
  EXPECT_EQ(r.mergedPoints + r.degenerateCells + r.invertedCells + r.duplicateCells, 0);
}

TEST(CleanTetrahedra, MergesDuplicatePointsExactly)
{
  // two tets sharing a face, but the second one written with its own copies of the face points
  TetMeshData d;
  d.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  d.tets = { 0, 1, 2, 3, 4, 5, 7, 6 };
  CleanResult r;
  ASSERT_TRUE(CleanTetrahedra(d.View(), CleanOptions(), r).IsOk());
  EXPECT_EQ(r.mergedPoints, 3);
  EXPECT_EQ(r.pointMap.size(), 5u);
  TetMesh m(PointView(d.points.data(), d.NumberOfPoints()), TetView(r.tets.data(), 2));
  // the output ids point into the merged point list: rebuild coordinates for the check
  std::vector<double> merged;
  for (Index p : r.pointMap)
    merged.insert(merged.end(), d.points.begin() + 3 * p, d.points.begin() + 3 * p + 3);
  TetMesh out(PointView(merged.data(), Index(r.pointMap.size())), TetView(r.tets.data(), 2));
  ASSERT_TRUE(out.BuildAdjacency().IsOk());
  EXPECT_EQ(out.BoundaryFaces().size(), 6u) << "after merging, the two cells share a face";
}

TEST(CleanTetrahedra, MergeTolerance)
{
  TetMeshData d = test::UnitTet();
  d.points.insert(d.points.end(), { 1e-9, 0, 0, 1, 1, 1 });
  d.tets.insert(d.tets.end(), { 4, 1, 3, 2, 5, 1, 3, 2 }); // duplicate of the unit tet near point 0
  CleanOptions exact;
  CleanResult r;
  CleanTetrahedra(d.View(), exact, r);
  EXPECT_EQ(r.mergedPoints, 0) << "exact merging must not merge points 1e-9 apart";
  CleanOptions tol;
  tol.mergeTolerance = 1e-6;
  CleanTetrahedra(d.View(), tol, r);
  EXPECT_EQ(r.mergedPoints, 1);
  EXPECT_EQ(r.duplicateCells, 0) << "cell (4,1,3,2) is inverted w.r.t. (0,1,2,3) after merging";
  EXPECT_EQ(r.invertedCells, 1);
  EXPECT_EQ(r.NumberOfCells(), 2);
}

TEST(CleanTetrahedra, RemovesDegenerateInvertedDuplicate)
{
  TetMeshData d = test::UnitTet();
  d.points.insert(d.points.end(), { 0.5, 0.5, 0, 2, 2, 2 });
  d.tets.insert(d.tets.end(),
    {
      0, 1, 2, 4, // flat: point 4 in the plane z = 0
      0, 2, 1, 3, // inverted copy
      1, 0, 3, 2, // duplicate (even permutation of cell 0)
      0, 0, 1, 2, // collapsed
    });
  CleanResult r;
  CleanTetrahedra(d.View(), CleanOptions(), r);
  EXPECT_EQ(r.degenerateCells, 1);
  EXPECT_EQ(r.invertedCells, 1);
  EXPECT_EQ(r.duplicateCells, 1);
  EXPECT_EQ(r.collapsedCells, 1);
  ASSERT_EQ(r.NumberOfCells(), 1);
  EXPECT_EQ(r.cellMap[0], 0);
  EXPECT_EQ(r.unusedPoints, 2) << "points 4 and 5 are not used by the remaining cell";
}

TEST(CleanTetrahedra, NearDegenerateTolerance)
{
  TetMeshData d = test::UnitTet();
  d.points[11] = 1e-7; // apex almost in the base plane: q ~ 1e-7
  CleanResult r;
  CleanTetrahedra(d.View(), CleanOptions(), r);
  EXPECT_EQ(r.NumberOfCells(), 1) << "default tolerance 1e-12 keeps a thin but valid cell";
  CleanOptions o;
  o.degenerateTolerance = 1e-6;
  CleanTetrahedra(d.View(), o, r);
  EXPECT_EQ(r.NumberOfCells(), 0);
  EXPECT_EQ(r.degenerateCells, 1);
}

TEST(CleanTetrahedra, InvertedPolicies)
{
  TetMeshData d = test::TwoTets();
  std::swap(d.tets[5], d.tets[6]); // invert cell 1
  CleanOptions o;
  CleanResult r;
  o.inverted = InvertedPolicy::Flip;
  CleanTetrahedra(d.View(), o, r);
  ASSERT_EQ(r.NumberOfCells(), 2);
  PointView pv(d.points.data(), d.NumberOfPoints());
  EXPECT_EQ(Orient3D(pv[r.pointMap[r.tets[4]]], pv[r.pointMap[r.tets[5]]],
              pv[r.pointMap[r.tets[6]]], pv[r.pointMap[r.tets[7]]]),
    1)
    << "a flipped cell must be positive";
  o.inverted = InvertedPolicy::Keep;
  CleanTetrahedra(d.View(), o, r);
  EXPECT_EQ(r.NumberOfCells(), 2);
  EXPECT_EQ(r.invertedCells, 1);
}

TEST(CleanTetrahedra, MostlyInvertedWarns)
{
  TetMeshData d = test::Block(3, 3, 3);
  for (std::size_t t = 0; t < d.tets.size(); t += 4)
    std::swap(d.tets[t + 1], d.tets[t + 2]);
  CleanResult r;
  Status st = CleanTetrahedra(d.View(), CleanOptions(), r);
  EXPECT_EQ(st.code, Status::Code::Warning) << st.message;
  EXPECT_EQ(r.NumberOfCells(), 0);
}

TEST(CleanTetrahedra, NonFiniteCoordinatesAreAnError)
{
  TetMeshData d = test::UnitTet();
  d.points[4] = std::nan("");
  CleanResult r;
  EXPECT_EQ(CleanTetrahedra(d.View(), CleanOptions(), r).code, Status::Code::Error);
  EXPECT_EQ(r.NumberOfCells(), 0);
}
