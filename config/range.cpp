#include "config/range.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace testbed::config {
namespace {

std::string Bound(double v, std::string_view name) {
  return name.empty() ? FormatNumber(v) : std::string(name);
}

}  // namespace

std::string MessageNumber(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

std::string FormatNumber(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : MessageNumber(v);
}

MaybeIssue CheckRange(double v, const Range& r, std::string_view unit, const std::string& key,
                      bool integer) {
  if (!std::isfinite(v)) return Issue(key, "must be a finite number, found " + MessageNumber(v));
  if (r.Contains(v)) return std::nullopt;
  std::string u;
  if (!unit.empty()) u.append(" ").append(unit);
  const std::string found = ", found " + (integer ? MessageNumber(v) : MessageNumber(v) + u);
  std::string why;
  if (!r.why.empty()) why.append(" (").append(r.why).append(")");
  const bool low = r.lo_open ? !(v > r.lo) : !(v >= r.lo);
  if (integer && low && r.hi == std::numeric_limits<double>::infinity()) {
    if (r.lo == 1 && !r.lo_open) return Issue(key, "must be a positive integer" + found);
    return Issue(key, "must be an integer >= " + MessageNumber(r.lo) + found);
  }
  if (integer && r.Bounded() && r.lo != -std::numeric_limits<double>::infinity() &&
      r.hi != std::numeric_limits<double>::infinity()) {
    return Issue(key, "must lie in " + MessageNumber(r.lo) + ".." + MessageNumber(r.hi) + u + found + why);
  }
  if (low) {
    return Issue(key, std::string("must be ") + (r.lo_open ? "> " : ">= ") + Bound(r.lo, r.lo_name) + u +
                          found + why);
  }
  return Issue(key, std::string("must be ") + (r.hi_open ? "< " : "<= ") + Bound(r.hi, r.hi_name) +
                        u + why + found);
}

std::string RangeText(const Range& r, bool integer) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto name = [](double v, std::string_view n) {
    std::string s = Bound(v, n);
    if (const size_t pi = s.find("pi"); pi != std::string::npos) s.replace(pi, 2, "π");
    return s;
  };
  if (integer && r.lo != -kInf && r.hi != kInf) return MessageNumber(r.lo) + " … " + MessageNumber(r.hi);
  std::string lo, hi;
  if (r.lo != -kInf) lo = std::string(r.lo_open ? "> " : "≥ ") + name(r.lo, r.lo_name);
  if (r.hi != kInf) hi = std::string(r.hi_open ? "< " : "≤ ") + name(r.hi, r.hi_name);
  if (!lo.empty() && !hi.empty()) return lo + " and " + hi;
  return lo + hi;
}

}  // namespace testbed::config
