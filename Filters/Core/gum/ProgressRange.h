// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ProgressRange.h
 * @brief One stage of a longer computation on a ProgressVisitor (its fraction mapped into a
 * sub-range of the whole), so that stages run one after another report one rising fraction.
 */
#ifndef gum_ProgressRange_h
#define gum_ProgressRange_h

#include "gum/Status.h"

namespace gum
{

/**
 * A stage of a longer computation: maps the stage's [0, 1] onto [begin, end] of `parent`'s range
 * (nothing when `parent` is null), so that stages run one after another report one rising
 * fraction. Answers what the parent answers.
 */
class ProgressRange : public ProgressVisitor
{
public:
  ProgressRange(ProgressVisitor* parent, double begin, double end)
    : Parent(parent), Begin(begin), End(end)
  {
  }
  bool Progress(double fraction) override
  {
    return !this->Parent ||
      this->Parent->Progress(this->Begin + (this->End - this->Begin) * fraction);
  }
  /// `this` where there is a parent, else null (callees skip their progress calls).
  ProgressVisitor* Get() { return this->Parent ? this : nullptr; }

private:
  ProgressVisitor* Parent;
  double Begin;
  double End;
};

} // namespace gum

#endif
