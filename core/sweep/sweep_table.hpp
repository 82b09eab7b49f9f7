// sweep.csv: one row per case of the sweep, in case order.
//
// Columns: case, folder, omega, fill, froude, status (finished | failed |
// unfinished | pending), regime, message, then every numeric figure found
// in the cases' summary.json files (nested objects as dotted names, e.g.
// poisson.iterations_max), in the order they first appear. The figures are
// read from the files, not listed here, so figures a run gains later appear
// in the table without a change to the sweep. A case without a value for a
// column has an empty cell. Written atomically: never half a table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/sweep/flat_json.hpp"
#include "core/sweep/sweep_record.hpp"

namespace drum::sweep {

struct CaseRow {
  SweepCase c;
  CaseRecord record;
  double froude = 0;
  std::string regime;               // from summary.json ("" if none)
  std::optional<FlatJson> summary;  // the case's summary.json, when readable
};

// radius: the drum radius of the sweep's scene (for the Froude number of
// cases without a summary yet); Fr = omega^2 R / g with g = 9.81.
std::vector<CaseRow> collect_rows(const std::string& out_dir, const std::vector<SweepCase>& cases, double radius);

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
Table make_table(const std::vector<CaseRow>& rows);
void write_sweep_csv(const std::string& path, const std::vector<CaseRow>& rows);

}  // namespace drum::sweep
