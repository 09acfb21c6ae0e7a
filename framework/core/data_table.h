#pragma once
// Numbers a module writes out for a student's own tools (a simulation's trajectory, an animation's
// pose track): a table of named columns, written as CSV or JSON.

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace gfxlab {

/// One cell: a number, or a name (a node's, an integrator's).
using DataCell = std::variant<double, std::string>;

/// A table: what it holds, its columns' names and its rows (each as many cells as there are columns).
struct DataTable {
  std::string what;  ///< "trajectory of cloth.json: rk4, h = 0.001 s, 2000 steps"
  std::vector<std::string> columns;
  std::vector<std::vector<DataCell>> rows;
};

/// Writes `table` to `path`: JSON ({"what", "columns", "rows": [[...], ...]}) for a path ending in
/// .json, else CSV (a header line of the column names, one line a row, numbers in full precision,
/// names quoted where they hold a comma, a quote or a line end). Throws InputError naming the path
/// when it cannot be written.
void write_data_table(const DataTable& table, const std::filesystem::path& path);

}  // namespace gfxlab
