// CSV tables for plotting: one header line naming each column and its unit ("z [d_1]"), then
// one line per row, numbers printed with 17 significant digits so they read back bit for bit.
#pragma once
#include <string>
#include <vector>

namespace io {

// Writes `columns` (all of equal length, one per header entry) to `path` atomically. Comment
// lines (provenance) come first, each prefixed with "# " (a comment containing newlines gives
// several lines). Throws RunError for unequal column lengths, a header/column count mismatch,
// a header entry containing ',', '"' or a newline, or a failed write.
void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns,
               const std::vector<std::string>& comment = {});

// A CSV table as write_csv writes it.
struct CsvTable {
  std::vector<std::string> comment;  // without the "# " prefix
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
};

// `s` cut at every `sep`; with skip_empty the empty pieces are left out ("a,,b" -> {a, b}),
// otherwise kept ("a,,b" -> {a, "", b}; "" -> {""}).
std::vector<std::string> split(const std::string& s, char sep, bool skip_empty);

// Reads a table written by write_csv. Throws InputError naming the file and the line for a
// missing file, a missing header, a row of the wrong width or a field that is not a number.
CsvTable read_csv(const std::string& path);

}  // namespace io
