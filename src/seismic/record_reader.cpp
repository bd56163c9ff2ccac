#include "seismic/record_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace seiche::seismic {

namespace {

constexpr const char* units_list[] = {"g", "m/s^2", "cm/s^2", nullptr};

// A field of a line: its text and 1-based column.
struct Field {
  std::string_view text;
  int column = 0;
};

struct Line {
  std::string_view text;
  int number = 0;
};

std::vector<Line> lines_of(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view l = text.substr(0, end);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back({l, ++number});
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

bool is_separator(char c, bool commas) {
  return c == ' ' || c == '\t' || (commas && (c == ',' || c == ';'));
}

std::vector<Field> fields_of(std::string_view line, bool commas) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i], commas)) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_separator(line[i], commas)) ++i;
    if (i > start) fields.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return fields;
}

bool parse_number(std::string_view text, double& value) {
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && !s.empty() && errno != ERANGE && std::isfinite(value);
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(int line, int column, const std::string& what) const {
    throw core::InputError(fmt::format("{}:{}:{}: {}", source_, line, column, what));
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw core::InputError(source_ + ": " + what);
  }
  double number(const Line& l, const Field& f, const char* what) const {
    double v = 0.0;
    if (!parse_number(f.text, v)) {
      fail(l.number, f.column,
           fmt::format("{} \"{}\" is not a finite number", what, std::string(f.text)));
    }
    return v;
  }
  // factor * the number in field f: an acceleration in m/s^2 that must stay finite.
  double acceleration(const Line& l, const Field& f, double factor) const {
    const double a = factor * number(l, f, "acceleration");
    if (!std::isfinite(a)) {
      fail(l.number, f.column,
           fmt::format("acceleration \"{}\" overflows in m/s^2 (times {:g} for the units and "
                       "scale); check the units and the value",
                       std::string(f.text), factor));
    }
    return a;
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

bool comment_or_blank(std::string_view l) {
  const std::size_t i = l.find_first_not_of(" \t");
  return i == std::string_view::npos || l[i] == '#';
}

// Column `spec` (a name in `header` or a number from 1) as a 0-based index.
int column_index(const Reader& r, const std::string& spec, const std::vector<std::string>& header,
                 const char* key) {
  double n = 0.0;
  if (parse_number(spec, n)) {
    if (n < 1 || n != std::floor(n)) {
      r.fail(fmt::format("{} = \"{}\": column numbers start at 1", key, spec));
    }
    return static_cast<int>(n) - 1;
  }
  const auto it = std::find(header.begin(), header.end(), spec);
  if (it != header.end()) return static_cast<int>(it - header.begin());
  std::string msg =
      fmt::format("{} = \"{}\" names no column; the header has: {}", key, spec,
                  header.empty() ? std::string("(no header row)") : core::join(header));
  const std::string near = core::nearest(spec, header);
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  r.fail(msg);
}

void check_times(const Reader& r, const Record& rec, const std::vector<int>& line_of_sample) {
  for (std::size_t i = 1; i < rec.t.size(); ++i) {
    if (!(rec.t[i] > rec.t[i - 1])) {
      r.fail(line_of_sample[i], 1,
             fmt::format("time {} does not increase (previous sample: {}); sort the record or "
                         "remove repeated times",
                         rec.t[i], rec.t[i - 1]));
    }
  }
}

Record parse_csv(std::string_view text, const Reader& r, const ReadOptions& o) {
  if (o.units.empty()) {
    r.fail("a csv ground-motion record needs its units: units = \"g\", \"m/s^2\" or \"cm/s^2\"");
  }
  const double factor = unit_factor(o.units) * o.scale;
  std::vector<Line> data;
  std::vector<std::string> header;
  for (const Line& l : lines_of(text)) {
    if (comment_or_blank(l.text)) continue;
    const auto fields = fields_of(l.text, true);
    double v = 0.0;
    if (data.empty() && header.empty() &&
        std::none_of(fields.begin(), fields.end(),
                     [&](const Field& f) { return parse_number(f.text, v); })) {
      for (const Field& f : fields) header.emplace_back(f.text);
      continue;
    }
    data.push_back(l);
  }
  const bool uniform = o.dt > 0.0;
  if (uniform && !o.time_column.empty()) {
    r.fail("give either dt (samples dt apart from t = 0) or time_column, not both");
  }
  const int time_col =
      uniform ? -1
              : column_index(r, o.time_column.empty() ? "1" : o.time_column, header, "time_column");
  const int acc_col =
      column_index(r, o.column.empty() ? (uniform ? "1" : "2") : o.column, header, "column");
  Record rec;
  rec.source = r.source();
  std::vector<int> line_of_sample;
  const int needed = std::max(time_col, acc_col) + 1;
  for (const Line& l : data) {
    const auto fields = fields_of(l.text, true);
    if (static_cast<int>(fields.size()) < needed) {
      r.fail(l.number, static_cast<int>(l.text.size()) + 1,
             fmt::format("{} field(s), but column {} is needed", fields.size(), needed));
    }
    const double t = uniform ? o.dt * static_cast<double>(rec.t.size())
                             : r.number(l, fields[static_cast<std::size_t>(time_col)], "time");
    rec.t.push_back(t);
    rec.a.push_back(r.acceleration(l, fields[static_cast<std::size_t>(acc_col)], factor));
    line_of_sample.push_back(l.number);
  }
  check_times(r, rec, line_of_sample);
  return rec;
}

// The units named on an AT2 file's third line, or "" when it names none.
std::string at2_units(const Reader& r, const Line& l) {
  const std::string u = upper(l.text);
  if (u.find("VELOCITY") != std::string::npos || u.find("DISPLACEMENT") != std::string::npos) {
    r.fail(l.number, 1,
           "this is not an acceleration record (the header says \"" + std::string(l.text) +
               "\"); use the .AT2 file of the record");
  }
  if (u.find("UNITS OF G") != std::string::npos) return "g";
  if (u.find("CM/S") != std::string::npos || u.find("GAL") != std::string::npos) return "cm/s^2";
  if (u.find("M/S") != std::string::npos) return "m/s^2";
  return "";
}

// NPTS and DT from "NPTS=  4000, DT=   .0050 SEC" or "4000   .0050   NPTS, DT".
void at2_size(const Reader& r, const Line& l, long& npts, double& dt) {
  const std::string u = upper(l.text);
  const std::size_t np = u.find("NPTS="), d = u.find("DT=");
  std::vector<Field> fields;
  if (np != std::string::npos && d != std::string::npos) {
    const auto after = [&](std::size_t at) {
      auto f = fields_of(l.text.substr(at), true);
      if (f.empty()) r.fail(l.number, static_cast<int>(at) + 1, "a number is missing here");
      f.front().column += static_cast<int>(at);
      return f.front();
    };
    fields = {after(np + 5), after(d + 3)};
  } else {
    fields = fields_of(l.text, true);
    if (fields.size() < 2) {
      r.fail(l.number, 1, "expected \"NPTS= n, DT= dt SEC\" (PEER NGA .AT2 header, line 4)");
    }
  }
  const double n = r.number(l, fields[0], "NPTS");
  dt = r.number(l, fields[1], "DT");
  if (n < 2 || n != std::floor(n) || n > 1e8) {
    r.fail(l.number, fields[0].column, "NPTS must be a whole number of at least 2");
  }
  if (!(dt > 0.0)) r.fail(l.number, fields[1].column, "DT must be positive");
  npts = static_cast<long>(n);
}

Record parse_at2(std::string_view text, const Reader& r, const ReadOptions& o) {
  const std::vector<Line> lines = lines_of(text);
  if (lines.size() < 4) {
    r.fail(static_cast<int>(lines.size()), 1,
           "a PEER .AT2 file has 4 header lines (2 titles, units, NPTS and DT) before the values");
  }
  std::string units = at2_units(r, lines[2]);
  if (units.empty()) {
    if (o.units.empty()) {
      r.fail(lines[2].number, 1,
             "the header names no units: set units = \"g\", \"m/s^2\" or "
             "\"cm/s^2\" in the case");
    }
    units = o.units;
  } else if (!o.units.empty() && unit_factor(o.units) != unit_factor(units)) {
    r.fail(lines[2].number, 1,
           fmt::format("the header says units of {}, the case says units = \"{}\"; remove the "
                       "case's units (or use scale) to keep the file's",
                       units, o.units));
  }
  long npts = 0;
  double dt = 0.0;
  at2_size(r, lines[3], npts, dt);
  const double factor = unit_factor(units) * o.scale;
  Record rec;
  rec.source = r.source();
  for (std::size_t k = 4; k < lines.size(); ++k) {
    for (const Field& f : fields_of(lines[k].text, true)) {
      if (static_cast<long>(rec.a.size()) == npts) {
        r.fail(lines[k].number, f.column,
               fmt::format("more values than NPTS = {} in the header", npts));
      }
      rec.t.push_back(dt * static_cast<double>(rec.a.size()));
      rec.a.push_back(r.acceleration(lines[k], f, factor));
    }
  }
  if (static_cast<long>(rec.a.size()) != npts) {
    r.fail(fmt::format("the header says NPTS = {} but the file has {} values (truncated?)", npts,
                       rec.a.size()));
  }
  return rec;
}

bool ends_with_at2(const std::string& source) {
  return source.size() >= 4 && upper(source.substr(source.size() - 4)) == ".AT2";
}

}  // namespace

const char* const* unit_names() {
  return units_list;
}

double unit_factor(const std::string& units) {
  if (units == "g") return standard_gravity;
  if (units == "m/s^2") return 1.0;
  if (units == "cm/s^2") return 0.01;
  throw core::InputError("unknown acceleration units \"" + units +
                         "\"; use \"g\", \"m/s^2\" or \"cm/s^2\"");
}

Record parse_record(std::string_view text, const std::string& source, const ReadOptions& o) {
  const Reader r(source);
  const std::string format =
      o.format == "auto" ? (ends_with_at2(source) ? "peer_at2" : "csv") : o.format;
  if (!std::isfinite(o.scale) || o.scale == 0.0) r.fail("scale must be a non-zero number");
  if (!(o.dt >= 0.0)) r.fail("dt must be positive (or 0: the record has a time column)");
  Record rec;
  if (format == "csv") {
    rec = parse_csv(text, r, o);
  } else if (format == "peer_at2") {
    rec = parse_at2(text, r, o);
  } else {
    r.fail("unknown record format \"" + format + "\"; use \"csv\", \"peer_at2\" or \"auto\"");
  }
  if (rec.t.size() < 2) {
    r.fail(fmt::format("{} sample(s): a ground-motion record needs at least 2", rec.t.size()));
  }
  if (!std::isfinite(rec.t.back())) {  // n dt overflowed (found by fuzz_ground_motion)
    r.fail(fmt::format("the sample times overflow ({} samples {:g} s apart): check DT or dt",
                       rec.t.size(), rec.t[1] - rec.t[0]));
  }
  return rec;
}

Record read_record(const std::filesystem::path& path, const ReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw core::InputError("cannot read the ground-motion record " + path.string() +
                           " (missing or unreadable); check `file` (relative to the case file)");
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_record(text.str(), path.string(), options);
}

}  // namespace seiche::seismic
