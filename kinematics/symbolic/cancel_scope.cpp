// The running thread's cancel flag, for the algebra's polls.
#include "cancel_scope.hpp"

namespace kinelab::symbolic {
namespace {

thread_local const CancelFlag* current_flag = nullptr;

}  // namespace

CancelScope::CancelScope(const CancelFlag* flag) : outer_(current_flag) { current_flag = flag; }

CancelScope::~CancelScope() { current_flag = outer_; }

void pollCancel() { stopIfCancelled(current_flag); }

}  // namespace kinelab::symbolic
