#include "outputs/gnuplot_figures.h"

#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "common/atomic_file.h"
#include "common/subprocess.h"
#include "outputs/number_text.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;

void WriteText(const fs::path& path, const std::string& text) { common::WriteFileChecked(path, text); }

// Why a tool may have failed to write into `dir` without saying so.
std::string FullnessOf(const fs::path& dir) {
  std::error_code ec;
  const fs::space_info space = fs::space(dir, ec);
  if (!ec && space.available < 4096) return "No space left on device";
  return "is the disk full, or a file-size limit reached?";
}

// gnuplot exits 0 even when it could not write a figure whole (a full disk leaves an empty
// or cut SVG): a PNG must end with its IEND chunk, an SVG with </svg>, a PDF with %%EOF.
bool LooksComplete(const fs::path& figure) {
  std::ifstream in(figure, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 16);
  std::string bytes(static_cast<size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(bytes.data(), tail);
  if (figure.extension() == ".png") {
    static const std::string kIend("IEND\xAE\x42\x60\x82", 8);
    return bytes.size() >= kIend.size() && bytes.compare(bytes.size() - kIend.size(), kIend.size(), kIend) == 0;
  }
  const std::string last = figure.extension() == ".pdf" ? "%%EOF" : "</svg>";
  const size_t end = bytes.find_last_not_of(" \n\r\t");
  return end != std::string::npos && end + 1 >= last.size() &&
         bytes.compare(end + 1 - last.size(), last.size(), last) == 0;
}

const char* Extension(scene::PlotFormat f) {
  switch (f) {
    case scene::PlotFormat::kPng: return ".png";
    case scene::PlotFormat::kSvg: return ".svg";
    case scene::PlotFormat::kPdf: return ".pdf";
  }
  return "";
}

void RunGnuplot(const fs::path& dir, const std::vector<std::string>& argv) {
  const fs::path log = dir / "gnuplot.log";
  int code = 0;
  try {
    // cairo writes the creation date in local time (its length varies with the offset)
    // and gnuplot may read the locale: the same bytes in every time zone and locale.
    common::Subprocess gnuplot({argv, false, fs::path("/dev/null"), log, dir, {"TZ=UTC", "LC_ALL=C"}});
    code = gnuplot.Wait();
  } catch (const common::ProgramNotFound& e) {
    throw std::runtime_error(std::string("plots need gnuplot: ") + e.what() +
                             "; install it (Debian: apt-get install gnuplot-nox) or run without plots (--no-plots)");
  }
  if (code == 0) return;
  // gnuplot echoes the offending command first; its message is the last line.
  std::ifstream f(log);
  std::string line, first;
  while (std::getline(f, line))
    if (!line.empty()) first = line;
  throw std::runtime_error("gnuplot " + (dir / argv.back()).string() + " failed (exit status " +
                           std::to_string(code) + "): " + first);
}

// cairo writes the wall-clock time into every PDF (/CreationDate (D:YYYYMMDDHHmmSS...)),
// whatever SOURCE_DATE_EPOCH says: overwritten in place, same length, so that the
// cross-reference table's byte offsets stay right and two renders give the same bytes.
void FixPdfDate(const fs::path& pdf) {
  std::ifstream in(pdf, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::string kKey = "/CreationDate (D:";
  const size_t at = bytes.find(kKey);
  if (at == std::string::npos) return;
  const size_t begin = at + kKey.size();
  const size_t end = bytes.find(')', begin);
  if (end == std::string::npos) return;
  static const std::string kFixed = "20000101000000";  // 1 January 2000, 00:00:00
  for (size_t i = begin; i < end; ++i) {
    const size_t k = i - begin;
    bytes[i] = k < kFixed.size() ? kFixed[k] : (k == kFixed.size() ? 'Z' : ' ');
  }
  common::WriteFileChecked(pdf, bytes);
}

}  // namespace

std::string GnuplotQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out.push_back(c);
    if (c == '\'') out.push_back(c);
  }
  out.push_back('\'');
  return out;
}

std::string GnuplotPlain(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') {
      out.push_back('\\');
    }
    out.push_back(c);
  }
  return out;
}

std::string FigureScript(const FigureFrame& f, const std::string& body) {
  const std::string font = "'sans," + NumberText(f.font_size) + "'";
  std::string formats;
  for (const scene::PlotFormat format : f.formats) {
    formats += (formats.empty() ? "" : " ") + std::string(scene::kPlotFormatNames.Name(format));
  }
  std::ostringstream s;
  s << "# " << f.name << " of " << f.of << ", written by testbed. `gnuplot " << f.name
    << ".gp` in this directory redraws it from the *.dat files beside it.\n"
    << "set encoding utf8\n"
    << "do for [fmt in '" << formats << "'] {\n"
    << "  reset\n  set grid\n"  // nothing carried over from another figure or format
    << "  if (fmt eq 'png') { set terminal pngcairo size " << f.width << "," << f.height << " font " << font << " }\n"
    << "  if (fmt eq 'svg') { set terminal svg size " << f.width << "," << f.height << " font " << font << " }\n"
    << "  if (fmt eq 'pdf') { set terminal pdfcairo size " << NumberText(f.width / 100.0) << "in,"
    << NumberText(f.height / 100.0) << "in font " << font << " }\n"
    << "  set output '" << f.name << ".'.fmt\n"
    << body << "  set output\n}\n";
  return s.str();
}

std::vector<std::string> FigureFileNames(const FigureSet& set) {
  std::vector<std::string> names;  // figures last: they are moved into place last
  for (const auto& [name, text] : set.data) names.push_back(name);
  for (const auto& [name, text] : set.scripts) names.push_back(name + ".gp");
  for (const auto& [name, text] : set.scripts) {
    for (const scene::PlotFormat f : set.formats) names.push_back(name + Extension(f));
  }
  return names;
}

std::vector<fs::path> WriteFigures(const FigureSet& set, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create plot directory '" + dir.string() + "'");
  // A scratch directory of its own inside `dir` (never one that was there before).
  std::string pattern = (dir / ".gnuplot-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) {
    throw std::runtime_error("cannot create a scratch directory in '" + dir.string() + "': " + std::strerror(errno));
  }
  const fs::path scratch = pattern;
  try {
    for (const auto& [name, text] : set.data) WriteText(scratch / name, text);
    std::vector<std::string> argv = {"gnuplot"};
    for (const auto& [name, text] : set.scripts) {
      WriteText(scratch / (name + ".gp"), text);
      argv.push_back(name + ".gp");
    }
    RunGnuplot(scratch, argv);
    for (const auto& [name, text] : set.scripts) {
      for (const scene::PlotFormat f : set.formats) {
        const fs::path figure = scratch / (name + Extension(f));
        if (!LooksComplete(figure)) {
          throw std::runtime_error("gnuplot did not write '" + (dir / figure.filename()).string() + "' whole (" +
                                   FullnessOf(scratch) + ")");
        }
        if (f == scene::PlotFormat::kPdf) FixPdfDate(figure);
      }
    }
    std::vector<fs::path> written;
    try {
      for (const std::string& name : FigureFileNames(set)) {
        fs::rename(scratch / name, dir / name);
        written.push_back(dir / name);
      }
    } catch (...) {
      for (const fs::path& p : written) fs::remove(p, ec);  // none rather than a mix
      throw;
    }
    fs::remove_all(scratch, ec);
    return written;
  } catch (...) {
    fs::remove_all(scratch, ec);
    throw;
  }
}

}  // namespace testbed::outputs
