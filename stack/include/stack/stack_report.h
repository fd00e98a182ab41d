#pragma once
#include <string_view>

#include "drivers/stack_report.h"
#include "stack/reactive_stack.h"
#include "stack/viewpoint_stack.h"

namespace stack {

// What each stack reports after a tick (drivers::StackReport): the reactive
// stack its obstacle map (paper 1, sec. 4) and behaviour; the viewpoint
// stack its objects moved into odom, its committed target and state
// (paper 2, secs. 3.2 and 5). A stack in another process publishes these.
drivers::StackReport report_of(const ReactiveStack& stack, drivers::TimeNs now_ns);
drivers::StackReport report_of(const ViewpointStack& stack, drivers::TimeNs now_ns);

std::string_view status_word(ViewpointStack::State state);

}  // namespace stack
