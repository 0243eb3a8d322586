#include "app/text_format.hpp"

#include <cstdarg>
#include <cstdio>

namespace umbra::app {

std::string format(const char* format, ...) {
  char buf[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  return buf;
}

}  // namespace umbra::app
