// timeseries.csv and one-shot CSV tables (profiles.csv, converge.csv,
// sweep.csv).
//
// Atomicity contract: the file on disk is always a complete CSV (header plus
// whole rows), never a torn line. TimeSeriesWriter keeps every row in memory
// and rewrites the whole file atomically (temporary file + rename, see
// atomic_file.hpp) when flush() is called, from add_row() once
// `min_interval_s` wall seconds have passed since the last write, and on
// destruction. The interval grows to 20x the duration of the last rewrite,
// so rewriting never costs more than ~5% of the run however long the file
// gets. A killed run loses at most the rows since the last flush; the file
// it leaves is the last flushed version. Numbers round-trip exactly (see
// format_roundtrip); NaN is written as "nan" and infinities as "inf"/"-inf"
// (what numpy and pandas read). Serial: the run calls it on rank 0 only.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace drum::io {

class TimeSeriesWriter {
 public:
  TimeSeriesWriter(std::string path, std::vector<std::string> columns, double min_interval_s = 5.0);
  ~TimeSeriesWriter();  // flushes; a failure there is swallowed (call flush() to see it)
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;

  // Restart: keeps the rows of an existing file at `path` whose first column
  // is <= t_max (rows past the checkpoint time are dropped). The header must
  // equal `columns`, else IoError. A missing file is not an error.
  void resume(double t_max);

  // One row, one value per column (else std::invalid_argument). May flush.
  void add_row(const std::vector<double>& values);
  // Rewrites the file now; IoError on failure (the previous file stays).
  void flush();

  size_t rows() const { return rows_.size(); }
  const std::string& path() const { return path_; }

 private:
  std::string text() const;

  std::string path_;
  std::vector<std::string> columns_;
  std::vector<std::string> rows_;  // formatted lines without the newline
  double min_interval_s_, interval_s_;
  bool dirty_ = true;
  std::chrono::steady_clock::time_point last_flush_;
};

// A CSV number: round-trip precision, "nan", "inf", "-inf".
std::string csv_number(double v);
// A CSV text cell, quoted when it holds a comma, quote or newline.
std::string csv_text(const std::string& s);

// One-shot tables, written atomically. Every row must have header.size()
// cells (else std::invalid_argument).
void write_csv_table(const std::string& path, const std::vector<std::string>& header,
                     const std::vector<std::vector<double>>& rows);
void write_csv_table(const std::string& path, const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows);

// Parses a CSV of numbers written by these writers (header + rows); IoError
// if unreadable or malformed. Used by resume() and tests.
void read_csv_table(const std::string& path, std::vector<std::string>& header,
                    std::vector<std::vector<double>>& rows);

}  // namespace drum::io
