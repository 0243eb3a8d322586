#pragma once
// The one place where program errors become exit codes:
//   0 success; 2 bad usage or bad input (UsageError, InputError and its kinds), with
//   "program: reason" on one line of stderr; 1 anything else (an internal error).
#include <functional>

namespace umbra::app {

int run_main(const char* program, const std::function<int()>& body);

}  // namespace umbra::app
