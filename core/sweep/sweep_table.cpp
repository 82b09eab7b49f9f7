#include "core/sweep/sweep_table.hpp"

#include <algorithm>

#include "core/io/atomic_file.hpp"
#include "core/io/csv_writer.hpp"

namespace drum::sweep {

namespace {

// Columns of their own, not repeated among the figures.
const char* const kFixed[] = {"case", "folder", "omega", "fill", "froude", "status", "regime", "message"};

bool fixed_column(const std::string& key) {
  return std::find(std::begin(kFixed), std::end(kFixed), key) != std::end(kFixed);
}

}  // namespace

std::vector<CaseRow> collect_rows(const std::string& out_dir, const std::vector<SweepCase>& cases, double radius) {
  std::vector<CaseRow> rows;
  for (const SweepCase& c : cases) {
    CaseRow r;
    r.c = c;
    r.record = read_case_record(out_dir, c);
    r.froude = c.omega * c.omega * radius / 9.81;
    if (r.record.state == CaseState::finished || r.record.state == CaseState::failed) {
      try {
        r.summary = parse_flat_json(io::read_file(case_dir(out_dir, c) + "/summary.json"));
      } catch (const std::exception&) {
        r.summary.reset();  // a failed run may have left none
      }
    }
    if (r.summary) {
      r.regime = r.summary->text("regime").value_or("");
      r.froude = r.summary->number("froude").value_or(r.froude);
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

Table make_table(const std::vector<CaseRow>& rows) {
  Table t;
  t.header.assign(std::begin(kFixed), std::end(kFixed));
  std::vector<std::string> figures;
  for (const CaseRow& r : rows) {
    if (!r.summary) continue;
    for (const auto& [key, v] : r.summary->items)
      if (v.kind == FlatValue::Kind::Number && !fixed_column(key) &&
          std::find(figures.begin(), figures.end(), key) == figures.end())
        figures.push_back(key);
  }
  t.header.insert(t.header.end(), figures.begin(), figures.end());
  for (const CaseRow& r : rows) {
    std::vector<std::string> cells = {std::to_string(r.c.index), r.c.name,         io::csv_number(r.c.omega),
                                      io::csv_number(r.c.fill),  io::csv_number(r.froude),
                                      state_name(r.record.state), r.regime,        r.record.message};
    for (const auto& key : figures) {
      const auto v = r.summary ? r.summary->number(key) : std::nullopt;
      cells.push_back(v ? io::csv_number(*v) : "");
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

void write_sweep_csv(const std::string& path, const std::vector<CaseRow>& rows) {
  Table t = make_table(rows);
  // csv_text quotes what needs it; write_csv_table's string form takes cells as given.
  for (auto& row : t.rows)
    for (auto& cell : row) cell = io::csv_text(cell);
  io::write_csv_table(path, t.header, t.rows);
}

}  // namespace drum::sweep
