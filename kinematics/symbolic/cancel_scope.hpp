// Stopping a derivation from another thread: the algebra's products and rewrites poll the flag
// that the running thread's CancelScope names. The flag travels by scope rather than by argument
// because the polls sit inside operators (a * b) that have no room for one.
#pragma once

#include "cancellation.hpp"

namespace kinelab::symbolic {

/// While it lives, pollCancel() on this thread throws Cancelled once `flag` is set (null: never).
/// Scopes nest; the innermost names the flag.
class CancelScope {
 public:
  explicit CancelScope(const CancelFlag* flag);
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const CancelFlag* outer_;
};

/// Throws Cancelled when this thread's innermost CancelScope's flag is set.
void pollCancel();

}  // namespace kinelab::symbolic
