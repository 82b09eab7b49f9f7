// CSV writers (see csv_writer.hpp for the atomicity contract).
#include "core/io/csv_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <unistd.h>

#include "core/io/atomic_file.hpp"
#include "core/io/json_writer.hpp"

namespace drum::io {
namespace {

std::string join(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t n = 0; n < cells.size(); ++n) {
    if (n > 0) line += ',';
    line += cells[n];
  }
  return line;
}

std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> cells(1);
  for (const char ch : line) {
    if (ch == ',') cells.emplace_back();
    else if (ch != '\r') cells.back() += ch;
  }
  return cells;
}

std::vector<std::string> text_cells(const std::vector<std::string>& header) {
  std::vector<std::string> out;
  for (const auto& h : header) out.push_back(csv_text(h));
  return out;
}

}  // namespace

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_roundtrip(v);
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

TimeSeriesWriter::TimeSeriesWriter(std::string path, std::vector<std::string> columns, double min_interval_s)
    : path_(std::move(path)), columns_(std::move(columns)), min_interval_s_(min_interval_s),
      interval_s_(min_interval_s), last_flush_(std::chrono::steady_clock::now()) {
  if (columns_.empty()) throw std::invalid_argument("TimeSeriesWriter: no columns for " + path_);
}

TimeSeriesWriter::~TimeSeriesWriter() {
  try {
    if (dirty_) flush();
  } catch (...) {
    // A destructor must not throw; the last good file stays on disk.
  }
}

void TimeSeriesWriter::resume(double t_max) {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  if (::access(path_.c_str(), F_OK) != 0) return;
  read_csv_table(path_, header, rows);
  if (header != columns_) throw IoError("cannot resume " + path_ + ": its columns differ from this run's");
  rows_.clear();
  for (const auto& r : rows) {
    if (!(r[0] <= t_max)) continue;
    std::vector<std::string> cells;
    for (const double v : r) cells.push_back(csv_number(v));
    rows_.push_back(join(cells));
  }
  dirty_ = true;
}

void TimeSeriesWriter::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("TimeSeriesWriter: row of " + std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns in " + path_);
  std::vector<std::string> cells;
  for (const double v : values) cells.push_back(csv_number(v));
  rows_.push_back(join(cells));
  dirty_ = true;
  const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush_).count();
  if (since >= interval_s_) flush();
}

std::string TimeSeriesWriter::text() const {
  std::string out = join(text_cells(columns_)) + "\n";
  for (const auto& r : rows_) out += r + "\n";
  return out;
}

void TimeSeriesWriter::flush() {
  const auto t0 = std::chrono::steady_clock::now();
  write_file_atomic(path_, text());
  last_flush_ = std::chrono::steady_clock::now();
  const double took = std::chrono::duration<double>(last_flush_ - t0).count();
  interval_s_ = std::max(min_interval_s_, 20.0 * took);
  dirty_ = false;
}

void write_csv_table(const std::string& path, const std::vector<std::string>& header,
                     const std::vector<std::vector<double>>& rows) {
  std::vector<std::vector<std::string>> text_rows;
  for (const auto& r : rows) {
    std::vector<std::string> cells;
    for (const double v : r) cells.push_back(csv_number(v));
    text_rows.push_back(std::move(cells));
  }
  write_csv_table(path, header, text_rows);
}

void write_csv_table(const std::string& path, const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows) {
  std::string out = join(text_cells(header)) + "\n";
  for (size_t n = 0; n < rows.size(); ++n) {
    if (rows[n].size() != header.size())
      throw std::invalid_argument("write_csv_table: row " + std::to_string(n) + " of " + path + " has " +
                                  std::to_string(rows[n].size()) + " cells for " + std::to_string(header.size()) +
                                  " columns");
    out += join(rows[n]) + "\n";
  }
  write_file_atomic(path, out);
}

void read_csv_table(const std::string& path, std::vector<std::string>& header,
                    std::vector<std::vector<double>>& rows) {
  const std::string text = read_file(path);
  header.clear();
  rows.clear();
  size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) throw IoError("malformed CSV " + path + ": line " + std::to_string(line_no + 1) + " has no end");
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const auto cells = split_line(line);
    if (line_no == 1) {
      header = cells;
      continue;
    }
    if (cells.size() != header.size())
      throw IoError("malformed CSV " + path + ": line " + std::to_string(line_no) + " has " +
                    std::to_string(cells.size()) + " cells for " + std::to_string(header.size()) + " columns");
    std::vector<double> r;
    for (const auto& c : cells) {
      char* stop = nullptr;
      const double v = std::strtod(c.c_str(), &stop);
      if (c.empty() || *stop != '\0')
        throw IoError("malformed CSV " + path + ": line " + std::to_string(line_no) + " cell '" + c + "' is not a number");
      r.push_back(v);
    }
    rows.push_back(std::move(r));
  }
  if (line_no == 0) throw IoError("malformed CSV " + path + ": empty file");
}

}  // namespace drum::io
