// The malformed-input corpora (tests/scenes/malformed_scenes.txt,
// tests/sweep/malformed_sweeps.txt) read back: each case is a `## ID | KEY | MESSAGE`
// line followed by its file's lines, with one '@' marking where the error must be
// reported (removed from the text).
#pragma once

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace testbed::testing_files {

struct CorpusCase {
  std::string id, key, message, text;
  int line = 0, column = 0;  // of the '@'; 0 when the case has none
};

inline std::string TrimSpaces(const std::string& s) {
  const size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

inline std::vector<CorpusCase> ReadCorpus(const std::string& path) {
  std::ifstream in(path);
  std::vector<CorpusCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      std::istringstream fields(line.substr(3));
      CorpusCase c;
      std::getline(fields, c.id, '|');
      std::getline(fields, c.key, '|');
      std::getline(fields, c.message);
      c.id = TrimSpaces(c.id);
      c.key = TrimSpaces(c.key);
      c.message = TrimSpaces(c.message);
      cases.push_back(c);
    } else if (!cases.empty()) {
      cases.back().text += line + "\n";
    }
  }
  for (CorpusCase& c : cases) {
    const size_t at = c.text.find('@');
    if (at == std::string::npos) continue;
    c.line = 1 + static_cast<int>(std::count(c.text.begin(), c.text.begin() + static_cast<long>(at), '\n'));
    const size_t line_start = c.text.rfind('\n', at);
    c.column = static_cast<int>(at - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
    c.text.erase(at, 1);
  }
  return cases;
}

}  // namespace testbed::testing_files
