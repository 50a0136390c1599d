// SPDX-License-Identifier: BSD-3-Clause
#include "gum/TetGenRunner.h"

#include <tetgen.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <sstream>

#if defined(__unix__) || defined(__APPLE__)
#define GUM_TETGEN_FORK 1
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#endif

namespace gum
{
namespace
{
using Clock = std::chrono::steady_clock;

bool Report(ProgressVisitor* progress, double fraction)
{
  return !progress || progress->Progress(fraction);
}

/// Fills TetGen's input with the PLC: one facet of one polygon per triangle.
void FillInput(const TetGenPlc& plc, tetgenio& in)
{
  in.firstnumber = 0;
  in.numberofpoints = plc.NumberOfPoints();
  in.pointlist = new REAL[plc.points.size()];
  std::copy(plc.points.begin(), plc.points.end(), in.pointlist);
  in.numberoffacets = plc.NumberOfTriangles();
  in.facetlist = new tetgenio::facet[std::size_t(in.numberoffacets)];
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      facet.polygonlist[0].vertexlist[k] = plc.triangles[std::size_t(3 * f + k)];
    }
  }
}

/// Runs TetGen in this process; returns a TetGenCode.
int TetrahedralizeInProcess(const TetGenPlc& plc, const TetGenJob& job, TetGenOutput& out)
{
  out = TetGenOutput();
  try
  {
    tetgenio in, result;
    FillInput(plc, in);
    tetgenbehavior behavior;
    std::vector<char> sw(job.switches.begin(), job.switches.end());
    sw.push_back('\0');
    if (!behavior.parse_commandline(sw.data()))
    {
      return 10;
    }
    tetrahedralize(&behavior, &in, &result);
    if (result.numberofcorners != 4 || result.numberofpoints < plc.NumberOfPoints() ||
      (result.numberoftetrahedra > 0 && !result.tetrahedronlist))
    {
      return TetGenCorrupt;
    }
    out.points.assign(result.pointlist, result.pointlist + 3 * std::size_t(result.numberofpoints));
    out.tets.assign(
      result.tetrahedronlist, result.tetrahedronlist + 4 * std::size_t(result.numberoftetrahedra));
    if (job.returnFaces && result.trifacelist)
    {
      out.faces.assign(
        result.trifacelist, result.trifacelist + 3 * std::size_t(result.numberoftrifaces));
    }
    return TetGenOk;
  }
  catch (int code)
  {
    return code > 0 ? code : TetGenUnknown;
  }
  catch (const std::bad_alloc&)
  {
    return TetGenBadAlloc;
  }
  catch (const std::exception&)
  {
    return TetGenException;
  }
  catch (...)
  {
    return TetGenUnknown;
  }
}

#ifdef GUM_TETGEN_FORK
/// Bytes of address space this process maps now (0 when unknown).
double MappedBytes()
{
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f)
  {
    return 0.0;
  }
  unsigned long pages = 0;
  const int read = std::fscanf(f, "%lu", &pages);
  std::fclose(f);
  return read == 1 ? double(pages) * double(sysconf(_SC_PAGESIZE)) : 0.0;
}

bool WriteAll(int fd, const void* data, std::size_t bytes)
{
  const char* p = static_cast<const char*>(data);
  while (bytes > 0)
  {
    const ssize_t w = write(fd, p, bytes);
    if (w < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      return false;
    }
    p += w;
    bytes -= std::size_t(w);
  }
  return true;
}

/// The message the child sends: this header, then the points, cells and faces.
struct ChildHeader
{
  std::int64_t magic;
  std::int64_t code;
  std::int64_t points;
  std::int64_t tets;
  std::int64_t faces;
};
constexpr std::int64_t HeaderMagic = 0x67756d54657447LL; // "gumTetG"

/// The forked child: silences TetGen, bounds it, runs it, sends the result and leaves without
/// clean-up. Never returns.
[[noreturn]] void RunChild(
  const TetGenPlc& plc, const TetGenJob& job, int writeEnd, double limitBytes)
{
  const int devnull = open("/dev/null", O_WRONLY);
  if (devnull >= 0)
  {
    dup2(devnull, 1);
    dup2(devnull, 2);
  }
  struct rlimit memory;
  memory.rlim_cur = memory.rlim_max = rlim_t(limitBytes);
  setrlimit(RLIMIT_AS, &memory);
  struct rlimit core;
  core.rlim_cur = core.rlim_max = 0;
  setrlimit(RLIMIT_CORE, &core);
  struct rlimit cpu;
  cpu.rlim_cur = cpu.rlim_max = rlim_t(std::ceil(job.timeLimitSeconds) + 2.0);
  setrlimit(RLIMIT_CPU, &cpu);
  TetGenOutput result;
  const int code = TetrahedralizeInProcess(plc, job, result);
  ChildHeader header{ HeaderMagic, code, std::int64_t(result.points.size() / 3),
    std::int64_t(result.tets.size() / 4), std::int64_t(result.faces.size() / 3) };
  bool ok = WriteAll(writeEnd, &header, sizeof(header));
  ok = ok && WriteAll(writeEnd, result.points.data(), result.points.size() * sizeof(double));
  ok = ok && WriteAll(writeEnd, result.tets.data(), result.tets.size() * sizeof(std::int64_t));
  ok = ok && WriteAll(writeEnd, result.faces.data(), result.faces.size() * sizeof(std::int64_t));
  close(writeEnd);
  _exit(ok ? 0 : 3);
}

/// The parent's side: reads everything the child sends into `buffer`, watching the clock and
/// the abort flag. Returns a TetGenCode; `finished` tells whether the message (or end of file)
/// arrived, `expected` the message's size once its header was read.
int ReadFromChild(int readEnd, const TetGenJob& job, ProgressVisitor* progress, double begin,
  double end, std::vector<char>& buffer, std::size_t& expected, bool& finished)
{
  const Clock::time_point start = Clock::now();
  expected = 0; // total bytes, known once the header has arrived
  finished = false;
  char chunk[1 << 16];
  while (!finished)
  {
    struct pollfd fd;
    fd.fd = readEnd;
    fd.events = POLLIN;
    fd.revents = 0;
    const int ready = poll(&fd, 1, 50);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (ready > 0)
    {
      const ssize_t r = read(readEnd, chunk, sizeof(chunk));
      if (r > 0)
      {
        buffer.insert(buffer.end(), chunk, chunk + r);
        if (expected == 0 && buffer.size() >= sizeof(ChildHeader))
        {
          ChildHeader header;
          std::memcpy(&header, buffer.data(), sizeof(header));
          if (header.magic != HeaderMagic || header.points < 0 || header.tets < 0 ||
            header.faces < 0)
          {
            return TetGenCorrupt;
          }
          expected = sizeof(header) + std::size_t(header.points) * 3 * sizeof(double) +
            std::size_t(header.tets) * 4 * sizeof(std::int64_t) +
            std::size_t(header.faces) * 3 * sizeof(std::int64_t);
        }
        finished = expected > 0 && buffer.size() >= expected;
        continue;
      }
      if (r == 0)
      {
        finished = true; // end of file: the child closed its end
        continue;
      }
      if (errno != EINTR && errno != EAGAIN)
      {
        return TetGenSystem;
      }
    }
    else if (ready < 0 && errno != EINTR)
    {
      return TetGenSystem;
    }
    if (elapsed > job.timeLimitSeconds)
    {
      return TetGenTimeout;
    }
    // TetGen reports no progress: move the bar towards `end` as time passes
    const double fraction = begin + (end - begin) * (elapsed / (elapsed + 2.0));
    if (!Report(progress, fraction))
    {
      return TetGenAborted;
    }
  }
  return TetGenOk;
}

/// Copies `count` values from the message at `p` into `to` and moves `p` past them (nothing to
/// copy when `count` is 0: an empty vector's data() may be null, which memcpy must not get).
template <class T>
void TakeFromMessage(const char*& p, std::size_t count, std::vector<T>& to)
{
  to.resize(count);
  if (count > 0)
  {
    std::memcpy(to.data(), p, count * sizeof(T));
  }
  p += count * sizeof(T);
}

/// Runs TetGen in a forked child under the job's limits; returns a TetGenCode.
int TetrahedralizeInChild(const TetGenPlc& plc, const TetGenJob& job, TetGenOutput& out,
  ProgressVisitor* progress, double begin, double end)
{
  out = TetGenOutput();
  int fds[2];
#ifdef __linux__
  // close-on-exec: a process another thread starts meanwhile must not inherit the pipe
  if (pipe2(fds, O_CLOEXEC) != 0)
#else
  if (pipe(fds) != 0)
#endif
  {
    return TetGenSystem;
  }
  // limit what TetGen may add to what is mapped now (the child shares the parent's mappings)
  const double limitBytes = MappedBytes() + std::max(1.0, job.memoryLimitMiB) * 1048576.0;
  const pid_t pid = fork();
  if (pid < 0)
  {
    close(fds[0]);
    close(fds[1]);
    return TetGenSystem;
  }
  if (pid == 0)
  {
    close(fds[0]);
    RunChild(plc, job, fds[1], limitBytes);
  }
  close(fds[1]);
  std::vector<char> buffer;
  std::size_t expected = 0;
  bool finished = false;
  const int code = ReadFromChild(fds[0], job, progress, begin, end, buffer, expected, finished);
  close(fds[0]);
  if (!finished)
  {
    kill(pid, SIGKILL);
  }
  // the child exits right after writing; reap it (it can not block: it is killed otherwise)
  int status = 0;
  pid_t waited;
  do
  {
    waited = waitpid(pid, &status, 0);
  } while (waited < 0 && errno == EINTR);
  if (code != TetGenOk)
  {
    return code;
  }
  if (buffer.size() < sizeof(ChildHeader) || buffer.size() != expected)
  {
    // no complete message: the child died (a signal: segfault, CPU limit, out of memory)
    if (waited == pid && WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
    {
      return TetGenTimeout;
    }
    return TetGenCrashed;
  }
  ChildHeader header;
  std::memcpy(&header, buffer.data(), sizeof(header));
  if (header.code != TetGenOk)
  {
    return int(header.code);
  }
  const char* p = buffer.data() + sizeof(header);
  TakeFromMessage(p, std::size_t(header.points) * 3, out.points);
  TakeFromMessage(p, std::size_t(header.tets) * 4, out.tets);
  TakeFromMessage(p, std::size_t(header.faces) * 3, out.faces);
  return TetGenOk;
}
#endif

} // namespace

int TetGenScaleExponent(const TetGenPlc& plc)
{
  double largest = 0.0;
  for (const double x : plc.points)
  {
    largest = std::max(largest, std::abs(x));
  }
  if (!(largest > 0.0) || !std::isfinite(largest))
  {
    return 0;
  }
  const int exponent = std::ilogb(largest);
  return exponent < -8 || exponent > 8 ? exponent : 0;
}

std::string DescribeTetGenCode(int code, const TetGenJob& job)
{
  std::ostringstream s;
  switch (code)
  {
    case 1:
    case TetGenBadAlloc:
      s << "TetGen ran out of memory (limit " << job.memoryLimitMiB << " MiB)";
      break;
    case 2:
      s << "TetGen hit an internal error";
      break;
    case 3:
      s << "TetGen found boundary faces that intersect each other (self-intersecting or "
           "non-conforming boundary)";
      break;
    case 4:
      s << "TetGen found a very small input feature (nearly coincident points or faces)";
      break;
    case 5:
      s << "TetGen found two boundary faces that are very close (nearly overlapping)";
      break;
    case 10:
      s << "TetGen rejected the input as invalid";
      break;
    case TetGenTimeout:
      s << "TetGen exceeded the time limit of " << job.timeLimitSeconds << " s";
      break;
    case TetGenCrashed:
      s << "TetGen crashed";
      break;
    case TetGenSystem:
      s << "TetGen could not be started (fork or pipe failed)";
      break;
    case TetGenCorrupt:
      s << "TetGen's result could not be read back";
      break;
    case TetGenException:
    case TetGenUnknown:
      s << "TetGen threw an exception";
      break;
    default:
      s << "TetGen failed with code " << code;
      break;
  }
  return s.str();
}

Status RunTetGen(const TetGenPlc& input, const TetGenJob& job, TetGenOutput& out,
  ProgressVisitor* progress, double begin, double end)
{
  const Clock::time_point start = Clock::now();
  // TetGen has tolerances that are not relative to the mesh: it crashed on meshes of extent
  // 1e-100 or 1e100 (issue 14). Coordinates far from 1 are scaled by a power of two, exactly,
  // and the result scaled back, so TetGen sees the mesh at unit size and the input points come
  // back bit for bit.
  const int exponent = TetGenScaleExponent(input);
  TetGenPlc scaledCopy;
  if (exponent != 0)
  {
    scaledCopy.triangles = input.triangles;
    scaledCopy.points.resize(input.points.size());
    for (std::size_t k = 0; k < input.points.size(); ++k)
    {
      scaledCopy.points[k] = std::ldexp(input.points[k], -exponent);
    }
  }
  const TetGenPlc& plc = exponent != 0 ? scaledCopy : input;
  int code;
#ifdef GUM_TETGEN_FORK
  if (job.isolate)
  {
    code = TetrahedralizeInChild(plc, job, out, progress, begin, end);
  }
  else
#endif
  {
    (void)begin;
    code = TetrahedralizeInProcess(plc, job, out);
    if (code == TetGenOk && !Report(progress, end))
    {
      code = TetGenAborted;
    }
  }
  if (exponent != 0)
  {
    for (double& x : out.points)
    {
      x = std::ldexp(x, exponent);
    }
  }
  out.code = code;
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (code == TetGenOk)
  {
    return Status::Ok();
  }
  if (code == TetGenAborted)
  {
    return Status::Aborted();
  }
  return Status::Error(DescribeTetGenCode(code, job));
}

} // namespace gum
