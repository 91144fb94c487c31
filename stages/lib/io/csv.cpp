#include "io/csv.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/errors.h"

namespace io {
void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns,
               const std::vector<std::string>& comment) {
  if (header.size() != columns.size())
    throw RunError("write_csv " + path + ": " + std::to_string(header.size()) +
                   " header entries but " + std::to_string(columns.size()) + " columns");
  if (header.empty()) throw RunError("write_csv " + path + ": no columns");
  for (const auto& h : header)
    if (h.find_first_of(",\"\n\r") != std::string::npos || h.empty())
      throw RunError("write_csv " + path + ": header entry '" + h +
                     "' is empty or contains ',', '\"' or a newline");
  const std::size_t rows = columns[0].size();
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].size() != rows)
      throw RunError("write_csv " + path + ": column '" + header[c] + "' has " +
                     std::to_string(columns[c].size()) + " values, column '" + header[0] +
                     "' has " + std::to_string(rows));

  std::string text;
  for (const auto& c : comment) {
    std::istringstream lines(c);
    std::string line;
    bool any = false;
    while (std::getline(lines, line)) {
      text += "# " + line + "\n";
      any = true;
    }
    if (!any) text += "# \n";
  }
  for (std::size_t c = 0; c < header.size(); ++c) text += (c ? "," : "") + header[c];
  text += "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) text += ',';
      text += core::number_text(columns[c][r]);
    }
    text += '\n';
  }
  write_text_atomic(path, text);
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open CSV file");
  CsvTable table;
  std::string line;
  std::size_t number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!have_header && line.rfind("#", 0) == 0) {
      table.comment.push_back(line.rfind("# ", 0) == 0 ? line.substr(2) : line.substr(1));
      continue;
    }
    if (!have_header) {
      table.header = split(line, ',', false);
      table.columns.assign(table.header.size(), {});
      have_header = true;
      continue;
    }
    if (line.empty()) continue;
    const auto fields = split(line, ',', false);
    if (fields.size() != table.header.size())
      throw InputError(path + ": line " + std::to_string(number) + " has " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(table.header.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const char* begin = fields[c].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(begin, &end);
      if (end == begin || *end != '\0')
        throw InputError(path + ": line " + std::to_string(number) + ", column '" +
                         table.header[c] + "': '" + fields[c] + "' is not a number");
      table.columns[c].push_back(v);
    }
  }
  if (!have_header) throw InputError(path + ": no header line");
  return table;
}

std::vector<std::string> split(const std::string& s, char sep, bool skip_empty) {
  std::vector<std::string> parts;
  std::string part;
  const auto cut = [&] {
    if (!skip_empty || !part.empty()) parts.push_back(part);
    part.clear();
  };
  for (char c : s) {
    if (c == sep)
      cut();
    else
      part += c;
  }
  cut();
  return parts;
}

}  // namespace io
