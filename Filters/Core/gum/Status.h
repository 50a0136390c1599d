// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Status.h
 * @brief Result status and progress visitor shared by every gum core algorithm.
 *
 * The core never prints, throws or aborts: every entry point returns a Status, and long
 * algorithms report progress through a ProgressVisitor that may answer "stop". The VTK
 * wrappers turn an Error into vtkErrorMacro + empty output, a Warning into vtkWarningMacro,
 * and map the visitor to UpdateProgress / CheckAbort.
 */
#ifndef gum_Status_h
#define gum_Status_h

#include <cstddef>
#include <string>
#include <utility>

namespace gum
{

/// Outcome of a core call.
struct Status
{
  enum class Code
  {
    Ok,      ///< result is complete and valid
    Warning, ///< result is valid but degraded (some input was skipped or repaired); see Message
    Error,   ///< no valid result; the output is empty or unchanged
    Aborted  ///< the progress visitor asked to stop; the output is empty
  };
  Code code = Code::Ok;
  std::string message;

  static Status Ok() { return {}; }
  static Status Warn(std::string m) { return { Code::Warning, std::move(m) }; }
  static Status Error(std::string m) { return { Code::Error, std::move(m) }; }
  static Status Aborted() { return { Code::Aborted, "aborted by the user" }; }

  bool IsOk() const { return code == Code::Ok; }
  /// True when a result exists (Ok or Warning).
  bool HasResult() const { return code == Code::Ok || code == Code::Warning; }

  /// Adds a warning to this status (keeps an Error or Aborted as it is).
  void AddWarning(const std::string& m)
  {
    if (code == Code::Ok)
    {
      code = Code::Warning;
    }
    if (code == Code::Warning)
    {
      message += message.empty() ? m : "; " + m;
    }
  }
};

/// Receives progress in [0, 1]; returning false asks the algorithm to stop.
class ProgressVisitor
{
public:
  virtual ~ProgressVisitor() = default;
  /// @return true to continue, false to abort.
  virtual bool Progress(double fraction) = 0;
};

/**
 * Helper used inside loops: calls the visitor at most every `stride` items, mapping
 * [0, total) onto [begin, end] of the overall progress range.
 */
class ProgressReporter
{
public:
  ProgressReporter(ProgressVisitor* visitor, std::size_t total, double begin = 0.0,
    double end = 1.0, std::size_t stride = 16384)
    : Visitor(visitor), Total(total ? total : 1), Begin(begin), End(end),
      Stride(stride ? stride : 1)
  {
  }
  /// @return false when the visitor asked to stop.
  bool Tick(std::size_t done)
  {
    if (!this->Visitor || (done % this->Stride) != 0)
    {
      return !this->Stopped;
    }
    double f = this->Begin + (this->End - this->Begin) * double(done) / double(this->Total);
    if (!this->Visitor->Progress(f))
    {
      this->Stopped = true;
    }
    return !this->Stopped;
  }
  bool Stopped = false;

private:
  ProgressVisitor* Visitor;
  std::size_t Total;
  double Begin;
  double End;
  std::size_t Stride;
};

} // namespace gum

#endif
