#include "config/scalars.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>

#include "config/scene_error.h"

namespace testbed::config {
namespace {

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Levenshtein distance (insert, delete, substitute), two rows.
size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string InUnit(std::string_view unit) {
  return unit.empty() ? "" : " (" + std::string(unit) + ")";
}

enum class NumberStatus { kOk, kNotANumber, kNonFinite, kOutOfRange };

struct ParsedNumber {
  NumberStatus status;
  double value = 0.0;
};

ParsedNumber ParseNumber(std::string_view text) {
  std::string_view body = text;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);  // from_chars has no '+'
  if (body.empty() || body.front() == '+' || (body.size() < text.size() && body.front() == '-')) {
    return {NumberStatus::kNotANumber};  // "++1", "+-1"
  }
  std::string_view unsigned_body = body.front() == '-' ? body.substr(1) : body;
  const std::string word = Lower(unsigned_body);
  if (word == ".inf" || word == ".nan" || word == "inf" || word == "nan" || word == "infinity") {
    return {NumberStatus::kNonFinite};
  }
  double v = 0.0;
  const char* end = body.data() + body.size();
  const auto [ptr, ec] = std::from_chars(body.data(), end, v);
  if (ec == std::errc::result_out_of_range) return {NumberStatus::kOutOfRange};
  if (ec != std::errc() || ptr != end) return {NumberStatus::kNotANumber};
  if (!std::isfinite(v)) return {NumberStatus::kNonFinite};
  return {NumberStatus::kOk, v};
}

// An integer's text for from_chars (which reads a '-' but no '+'): without a leading '+',
// and empty (no integer) for "+-5".
std::string_view IntegerBody(std::string_view text) {
  if (text.empty() || text.front() != '+') return text;
  text.remove_prefix(1);
  return !text.empty() && text.front() == '-' ? std::string_view() : text;
}

}  // namespace

bool IsNumberText(std::string_view text) { return ParseNumber(text).status != NumberStatus::kNotANumber; }

bool IsIntegerText(std::string_view text) {
  std::string_view body = IntegerBody(text);
  if (!body.empty() && body.front() == '-') body.remove_prefix(1);
  return !body.empty() && body.find_first_not_of("0123456789") == std::string_view::npos;
}

bool IsBoolText(std::string_view text) {
  const std::string word = Lower(text);
  return word == "true" || word == "false";
}

void Fail(const Source& at, const std::string& path, const std::string& message) {
  throw SceneError(at, path, message);
}

void Fail(const Node& at, const std::string& path, const std::string& message) {
  throw SceneError(at.source, path, message);
}

double ReadNumber(const Node& n, const std::string& path, std::string_view unit) {
  const std::string expected = "expected a number" + InUnit(unit) + ", found ";
  if (!n.IsScalar()) Fail(n, path, expected + n.Describe());
  if (n.quoted) Fail(n, path, expected + n.Describe() + "; remove the quotes");
  const ParsedNumber p = ParseNumber(n.text);
  switch (p.status) {
    case NumberStatus::kOk: return p.value;
    case NumberStatus::kNonFinite:
      Fail(n, path, "expected a finite number" + InUnit(unit) + ", found " + Quoted(n.text));
    case NumberStatus::kOutOfRange:
      Fail(n, path, Quoted(n.text) + " is outside the range of a double-precision number");
    case NumberStatus::kNotANumber: break;
  }
  Fail(n, path, expected + n.Describe());
}

long ReadInteger(const Node& n, const std::string& path) {
  const std::string expected = "expected an integer, found ";
  if (!n.IsScalar()) Fail(n, path, expected + n.Describe());
  if (n.quoted) Fail(n, path, expected + n.Describe() + "; remove the quotes");
  const std::string_view text = IntegerBody(n.text);
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc() && ptr == end && !text.empty()) return v;
  if (ec == std::errc::result_out_of_range) Fail(n, path, Quoted(n.text) + " is too large");
  Fail(n, path, expected + n.Describe());
}

bool ReadBool(const Node& n, const std::string& path) {
  if (n.IsScalar() && !n.quoted) {
    const std::string word = Lower(n.text);
    if (IsBoolText(word)) return word == "true";
    if (word == "yes" || word == "no" || word == "on" || word == "off" || word == "y" ||
        word == "n") {
      Fail(n, path, "expected a boolean (true or false), found " + Quoted(n.text) +
                        "; YAML 1.1 spellings such as yes/no/on/off are not accepted");
    }
  }
  Fail(n, path, "expected a boolean (true or false), found " + n.Describe());
}

std::string ReadString(const Node& n, const std::string& path) {
  if (!n.IsScalar()) Fail(n, path, "expected a string, found " + n.Describe());
  return n.text;
}

std::string_view ElementUnit(std::string_view unit, size_t i) {
  if (unit.find(", ") == std::string_view::npos) return unit;
  for (size_t k = 0; k < i; ++k) {
    const size_t comma = unit.find(", ");
    if (comma == std::string_view::npos) return unit;
    unit.remove_prefix(comma + 2);
  }
  return unit.substr(0, unit.find(", "));
}

// Short words only match case-insensitively: one edit turns "x" into "y", which is no
// suggestion.
std::string DidYouMean(std::string_view word, const std::vector<std::string>& allowed) {
  const std::string lower = Lower(word);
  const size_t budget = lower.size() / 3;
  std::optional<std::string> best;
  size_t best_distance = budget + 1;
  for (const std::string& candidate : allowed) {
    const size_t d = EditDistance(lower, Lower(candidate));
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best ? " (did you mean '" + *best + "'?)" : "";
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

}  // namespace testbed::config
