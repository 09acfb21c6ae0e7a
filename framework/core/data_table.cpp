// Writes a DataTable as CSV or JSON (see data_table.h).
#include "core/data_table.h"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace gfxlab {

namespace {

/// A number in full precision ("%.17g"), a name quoted when CSV needs it.
std::string csv_cell(const DataCell& cell) {
  if (const double* v = std::get_if<double>(&cell)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", *v);
    return text;
  }
  const std::string& name = std::get<std::string>(cell);
  if (name.find_first_of(",\"\n\r") == std::string::npos) return name;
  std::string quoted = "\"";
  for (const char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

void write_data_table(const DataTable& table, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string() + ": cannot be written");
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".json") {
    nlohmann::json rows = nlohmann::json::array();
    for (const std::vector<DataCell>& row : table.rows) {
      nlohmann::json cells = nlohmann::json::array();
      for (const DataCell& cell : row) std::visit([&](const auto& v) { cells.push_back(v); }, cell);
      rows.push_back(std::move(cells));
    }
    out << nlohmann::json{{"what", table.what}, {"columns", table.columns}, {"rows", rows}}.dump(1) << "\n";
  } else {
    for (std::size_t c = 0; c < table.columns.size(); ++c)
      out << (c ? "," : "") << csv_cell(table.columns[c]);
    out << "\n";
    for (const std::vector<DataCell>& row : table.rows) {
      for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << csv_cell(row[c]);
      out << "\n";
    }
  }
  if (!out) throw InputError(path.string() + ": cannot be written");
}

}  // namespace gfxlab
