#include "outputs/number_text.h"

#include <charconv>
#include <stdexcept>
#include <system_error>

namespace testbed::outputs {

void AppendNumber(std::string* out, double value) {
  char buffer[32];  // the longest shortest form, e.g. -2.2250738585072014e-308, is 24
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (r.ec != std::errc()) throw std::logic_error("AppendNumber: buffer too small");
  out->append(buffer, r.ptr);
}

std::string NumberText(double value) {
  std::string text;
  AppendNumber(&text, value);
  return text;
}

}  // namespace testbed::outputs
