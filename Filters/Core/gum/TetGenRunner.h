// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TetGenRunner.h
 * @brief One bounded run of TetGen 1.5 on a piecewise linear complex (points and triangles):
 * in a forked child process (POSIX) under an address-space, CPU-time and wall-clock limit, or in
 * this process; TetGen's error codes, exceptions, crashes and time-outs become a Status.
 *
 * Used by gum::Convexify (thesis §4.1), which chooses TetGen's switches. In the child, TetGen's
 * output is silenced and the result comes back through a pipe, so a run-away or crashing TetGen
 * never takes the caller with it; the caller's progress visitor is asked while the child runs
 * (TetGen itself reports no progress) and can stop it. Without fork (or with `isolate` false)
 * TetGen runs in this process and only its exceptions and error codes are caught.
 *
 * Thread safety: reentrant; the forked child inherits only the calling thread.
 */
#ifndef gum_TetGenRunner_h
#define gum_TetGenRunner_h

#include "gum/Status.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gum
{

/// The piecewise linear complex handed to TetGen: points and triangles in a compact numbering.
struct TetGenPlc
{
  std::vector<double> points; ///< xyz
  std::vector<int> triangles; ///< 3 point ids (into points) per triangle
  int NumberOfPoints() const { return int(this->points.size() / 3); }
  int NumberOfTriangles() const { return int(this->triangles.size() / 3); }
};

/// What to run and within which bounds.
struct TetGenJob
{
  std::string switches;            ///< TetGen's command-line switches without the dash
  bool returnFaces = false;        ///< also return TetGen's triangle list (its -d check's result)
  double timeLimitSeconds = 300.0; ///< wall clock (and, plus 2 s, CPU time in the child), > 0
  double memoryLimitMiB = 8192.0;  ///< address space the child may add to the caller's
  bool isolate = true;             ///< run in a forked child (POSIX only; else in this process)
};

/// Outcome codes of one TetGen run: 0 success, > 0 TetGen's own error code (1 out of memory,
/// 2 internal error, 3 self-intersecting facets, 4 tiny feature, 5 nearly overlapping facets,
/// 10 invalid input), < 0 one of these.
enum TetGenCode : int
{
  TetGenOk = 0,
  TetGenBadAlloc = -1,
  TetGenException = -2,
  TetGenUnknown = -3,
  TetGenTimeout = -4,
  TetGenCrashed = -5,
  TetGenSystem = -6,
  TetGenAborted = -7,
  TetGenCorrupt = -8
};

struct TetGenOutput
{
  std::vector<double> points;      ///< xyz; the first are the PLC's points
  std::vector<std::int64_t> tets;  ///< 4 point ids per cell, TetGen's orientation
  std::vector<std::int64_t> faces; ///< 3 point ids per triangle (only with returnFaces)
  int code = TetGenOk;             ///< a TetGenCode or TetGen's error code
  double seconds = 0.0;            ///< wall-clock time of the run
};

/**
 * Runs TetGen on `plc` as `job` says. Ok: `out` holds the result. Aborted: the progress visitor
 * asked to stop (asked with fractions from `begin` towards `end` while the child runs, and with
 * `end` after an in-process run). Error: the message says why (DescribeTetGenCode), `out.code`
 * says it as a number and `out` holds no cells.
 */
Status RunTetGen(const TetGenPlc& plc, const TetGenJob& job, TetGenOutput& out,
  ProgressVisitor* progress = nullptr, double begin = 0.0, double end = 1.0);

/**
 * The power of two RunTetGen scales the PLC by (points times 2^-e, result times 2^e, exact):
 * e = ilogb of the largest coordinate magnitude when that lies outside [2^-8, 2^9), else 0.
 * TetGen's tolerances are not all relative to the mesh (it crashed on meshes of extent 1e-100
 * and 1e100), so it runs on the mesh at about unit size.
 */
int TetGenScaleExponent(const TetGenPlc& plc);

/// A sentence for a TetGen outcome code (the job's limits named where they were hit).
std::string DescribeTetGenCode(int code, const TetGenJob& job);

} // namespace gum

#endif
