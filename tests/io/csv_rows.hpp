#pragma once
// For tests that read a CSV history back: its rows as numbers, the header dropped ("nan" reads
// as NaN).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace seiche::test {

inline std::vector<std::vector<double>> csv_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> out;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stod(cell));
    out.push_back(row);
  }
  return out;
}

}  // namespace seiche::test
