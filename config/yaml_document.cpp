#include "config/yaml_document.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "config/config_issue.h"
#include "config/scene_error.h"
#include "config/yaml_tree_builder.h"

namespace testbed::config {
namespace {

// Marks are 0-based; a node that has no place is reported at 1:1.
Source At(const std::shared_ptr<const std::string>& label, const YAML::Mark& mark) {
  const bool null = mark.is_null() || mark.line < 0 || mark.column < 0;
  return {label, false, null ? 1 : mark.line + 1, null ? 1 : mark.column + 1};
}

// What a scan of the text finds without parsing it (1-based line, column).
struct TextScan {
  std::optional<std::pair<int, int>> too_deep;    // where the nesting first exceeds the limit
  std::optional<std::pair<int, int>> open_quote;  // a quoted value never closed, where it opens
};

// Whether a quote at text[i] opens a quoted scalar: only where a value or key begins (at
// the line's first character, or after `: `, `- `, `[`, `{`, `,`, `? `); elsewhere (`it's`)
// it is part of a plain scalar.
bool OpensQuote(const std::string& text, size_t line_start, size_t i) {
  size_t k = i;
  while (k > line_start && (text[k - 1] == ' ' || text[k - 1] == '\t')) --k;
  if (k == line_start) return true;
  const char before = text[k - 1];
  if (before == '[' || before == '{' || before == ',') return true;
  return k < i && (before == ':' || before == '-' || before == '?');
}

// The column after the indentation and the `- ` and `? ` indicators that start the line:
// where its key or value begins.
size_t AfterIndicators(const std::string& text, size_t line_start, size_t end) {
  size_t k = line_start;
  while (k < end) {
    if (text[k] == ' ') ++k;
    else if ((text[k] == '-' || text[k] == '?') && k + 1 < text.size() && text[k + 1] == ' ') k += 2;
    else break;
  }
  return k - line_start;
}

// Whether a `|` or `>` at text[i] starts a block scalar (`key: |`, `- >-`, `key: |2 # c`):
// after `: ` or after the line's `- `/`? ` indicators alone, with only indentation and
// chomping indicators and a comment after it. Returns the indentation its content lines
// exceed (the key's or the entry's column), or npos.
size_t BlockScalarParent(const std::string& text, size_t line_start, size_t i, size_t end) {
  size_t j = i + 1;
  while (j < end && j < i + 3 && (text[j] == '-' || text[j] == '+' || (text[j] >= '1' && text[j] <= '9'))) ++j;
  const size_t header_end = j;
  while (j < end && (text[j] == ' ' || text[j] == '\t')) ++j;
  if (j < end && text[j] != '\r' && !(text[j] == '#' && j > header_end)) return std::string::npos;
  size_t k = i;
  while (k > line_start && (text[k - 1] == ' ' || text[k - 1] == '\t')) --k;
  if (k == i || k == line_start) return std::string::npos;
  const char before = text[k - 1];
  if (before == ':') return AfterIndicators(text, line_start, end);  // the key's column
  if ((before == '-' || before == '?') && AfterIndicators(text, line_start, end) == i - line_start) {
    return k - 1 - line_start;  // the entry's own indicator
  }
  return std::string::npos;
}

// The nesting of maps and sequences, bounded from above (block levels from indentation and
// `- ` entries, flow levels from brackets outside quotes and comments; deliberately coarse:
// a scene nests about 6 deep, the limit is 64), and quoted values left open (yaml-cpp
// would silently run them to the end of the file). A block scalar's content is text.
TextScan ScanText(const std::string& text, int limit) {
  TextScan scan;
  std::vector<size_t> indents;  // block levels open at the current line
  int flow = 0;                 // open [ and {
  char quote = 0;               // inside '...' or "..." (they may span lines)
  // In a block scalar: the indentation its lines exceed (npos: in none).
  size_t block = std::string::npos;
  int line = 1;
  for (size_t pos = 0, end = 0; pos < text.size(); pos = end + 1, ++line) {
    end = std::min(text.find('\n', pos), text.size());
    size_t i = pos;
    while (i < end && text[i] == ' ') ++i;
    if (block != std::string::npos && (i == end || text[i] == '\r' || i - pos > block)) continue;  // its text
    block = std::string::npos;
    const bool blank = i == end || text[i] == '#' || text[i] == '\r';
    if (flow == 0 && quote == 0 && !blank) {
      const size_t indent = i - pos;
      while (!indents.empty() && indents.back() > indent) indents.pop_back();
      if (indents.empty() || indents.back() < indent) indents.push_back(indent);
    }
    int dashes = 0;
    for (; i < end; ++i) {
      const char c = text[i];
      if (quote != 0) {
        if (c == '\\' && quote == '"') ++i;
        else if (c == '\'' && quote == '\'' && i + 1 < end && text[i + 1] == '\'') ++i;  // ''
        else if (c == quote) quote = 0;
        continue;
      }
      if (c == '#' && (i == pos || text[i - 1] == ' ' || text[i - 1] == '\t')) break;
      if ((c == '\'' || c == '"') && OpensQuote(text, pos, i)) {
        quote = c;
        scan.open_quote = std::make_pair(line, static_cast<int>(i - pos) + 1);
        continue;
      }
      if ((c == '|' || c == '>') && flow == 0) {
        block = BlockScalarParent(text, pos, i, end);
        if (block != std::string::npos) break;
      }
      if (c == '-' && flow == 0 && (i + 1 == end || text[i + 1] == ' ')) ++dashes;
      if (c == '[' || c == '{') ++flow;
      if ((c == ']' || c == '}') && flow > 0) --flow;
      if (!scan.too_deep && static_cast<int>(indents.size()) + dashes + flow > limit) {
        scan.too_deep = std::make_pair(line, static_cast<int>(i - pos) + 1);
      }
    }
  }
  if (quote == 0) scan.open_quote.reset();
  return scan;
}

[[noreturn]] void FileError(const std::string& path, const std::string& message) {
  throw SceneError(path, 1, 1, "<file>", message);
}

// Opens without blocking (a FIFO with no writer) and never a controlling terminal.
int OpenForReading(const std::string& path) {
  if (path == "-") return STDIN_FILENO;
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd >= 0) return fd;
  const int err = errno;
  if (err == ENOENT) {
    std::error_code ec;
    const bool relative = std::filesystem::path(path).is_relative();
    FileError(path, "no such file" + (relative ? " (relative to the working directory " +
                                                     std::filesystem::current_path(ec).string() + ")"
                                               : std::string()));
  }
  FileError(path, std::string("cannot open the file for reading: ") + std::strerror(err));
}

}  // namespace

std::string DocumentLabel(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::string ReadDocumentFile(const std::string& path, std::string_view what) {
  const int fd = OpenForReading(path);
  struct FdCloser {
    int fd;
    ~FdCloser() {
      if (fd != STDIN_FILENO) close(fd);
    }
  } closer{fd};
  struct stat st {};
  if (fstat(fd, &st) != 0) FileError(path, std::string("cannot read the file: ") + std::strerror(errno));
  const std::string file = "a YAML " + std::string(what) + " file";
  if (S_ISDIR(st.st_mode)) FileError(path, "is a directory, expected " + file);
  if (path != "-" && !S_ISREG(st.st_mode)) {
    FileError(path, "is not a regular file (a device, FIFO or socket), expected " + file);
  }
  const std::string limit = std::to_string(kMaxDocumentBytes >> 20) + " MiB";
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > kMaxDocumentBytes) {
    FileError(path, "is " + std::to_string(st.st_size) + " bytes; " + file + " may hold at most " + limit);
  }
  if (path != "-") fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string bytes;
  char buffer[65536];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) FileError(path, std::string("reading the file failed: ") + std::strerror(errno));
    if (n == 0) break;
    bytes.append(buffer, static_cast<size_t>(n));
    if (bytes.size() > kMaxDocumentBytes) FileError(path, "holds more than " + limit + "; " + file + " may hold at most that");
  }
  return bytes;
}

namespace {

// Records where a document starts; the other parser events are of no interest.
class DocumentStartRecorder : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> start;

  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

void RefuseUnreadable(const std::shared_ptr<const std::string>& label, const std::string& text,
                      std::string_view what) {
  if (text.size() > kMaxDocumentBytes) {
    throw SceneError(Source{label, false, 1, 1}, "<file>",
                     "the text is " + std::to_string(text.size()) + " bytes; a " + std::string(what) +
                         " may hold at most " + std::to_string(kMaxDocumentBytes >> 20) + " MiB");
  }
  const TextScan scan = ScanText(text, kMaxDocumentDepth);
  if (scan.too_deep) {
    throw SceneError(Source{label, false, scan.too_deep->first, scan.too_deep->second}, "<yaml>",
                     "nested more than " + std::to_string(kMaxDocumentDepth) +
                         " levels deep (maps and sequences); a " + std::string(what) + " needs far fewer");
  }
  if (scan.open_quote) {
    throw SceneError(Source{label, false, scan.open_quote->first, scan.open_quote->second}, "<yaml>",
                     "YAML syntax error: the quoted value that starts here is never closed");
  }
}

}  // namespace

Node ParseYamlDocument(const std::string& text, const std::string& file_label,
                       std::string_view what, std::string_view keys_hint) {
  const auto label = std::make_shared<const std::string>(file_label);
  const auto place = [&label](const YAML::Mark& m) { return At(label, m); };
  RefuseUnreadable(label, text, what);
  // One pass of the parser: the first document builds the tree, and the start of a second
  // one (not YAML::LoadAll: in yaml-cpp 0.7 it loops forever, allocating, on a stray
  // top-level ',', where the parser never consumes the token and reports an endless series
  // of null documents; such a "second document" starts where the first one did).
  std::istringstream in(text);
  YAML::Parser parser(in);
  YamlTreeBuilder builder(place, "", place(YAML::Mark::null_mark()));
  DocumentStartRecorder second;
  try {
    if (parser.HandleNextDocument(builder)) parser.HandleNextDocument(second);
  } catch (const YAML::Exception& e) {
    throw SceneError(place(e.mark), "<yaml>", "YAML syntax error: " + e.msg);
  }
  const std::optional<YAML::Mark>& first = builder.document_start();
  Node& root = builder.root();
  const std::string noun(what);
  if (first && second.start && second.start->pos == first->pos) {
    const auto pos = static_cast<size_t>(std::max(first->pos, 0));
    std::string found = "input";
    if (pos < text.size()) found = {'\'', text[pos], '\''};
    throw SceneError(place(*first), "<yaml>", "YAML syntax error: unexpected " + found);
  }
  if (!first || root.IsNull()) {
    throw SceneError(place(first.value_or(YAML::Mark::null_mark())), "<root>",
                     "the " + noun + " is empty; expected a map with at least " +
                         std::string(keys_hint));
  }
  if (second.start) {
    throw SceneError(place(*second.start), "<root>",
                     "found a second YAML document; a " + noun + " file holds exactly one");
  }
  if (!root.IsMap()) {
    // Not quoted: the file may be anything (a password file given as a base scene).
    throw SceneError(root.source, "<root>",
                     "a " + noun + " must be a map of keys (" + std::string(keys_hint) + ", ...), found " +
                         (root.IsSequence() ? "a sequence" : "text (" + std::to_string(root.text.size()) + " bytes)"));
  }
  if (builder.first_key_error()) throw *builder.first_key_error();
  return std::move(root);
}

Node ParseOptionValue(std::string_view value, const std::shared_ptr<const std::string>& option,
                      int first_column, const std::string& path) {
  // An option is one line: its places are columns, counted from the option's start.
  const auto place = [&option, first_column](const YAML::Mark& m) {
    const int column = m.is_null() || m.column < 0 ? 0 : m.column;
    return Source{option, true, 1, first_column + column};
  };
  std::istringstream in{std::string(value)};
  YAML::Parser parser(in);
  YamlTreeBuilder builder(place, path, Source{option, true, 1, first_column});
  try {
    parser.HandleNextDocument(builder);
  } catch (const YAML::Exception& e) {
    throw SceneError(place(e.mark), path, "YAML syntax error in the value: " + e.msg);
  }
  if (builder.first_key_error()) throw *builder.first_key_error();
  return std::move(builder.root());
}

}  // namespace testbed::config
