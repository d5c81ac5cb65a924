#pragma once
// An independent reading of a raw text cell, for spot checks of the importer: plain
// std::getline and std::stod, no code shared with acquisition/scope.
#include <fstream>
#include <stdexcept>
#include <string>

namespace spud::test {

// Cell `col` (0-based) of 1-based line `line` of `path`, split at `delim`; with
// `decimalComma` the ',' inside the cell becomes '.'. Returns the number it holds.
inline double rawCell(const std::string& path, std::size_t line, std::size_t col, char delim = ',',
                      bool decimalComma = false) {
  std::ifstream in(path, std::ios::binary);
  std::string s;
  for (std::size_t i = 0; i < line; ++i)
    if (!std::getline(in, s)) throw std::runtime_error(path + ": no line " + std::to_string(line));
  std::size_t start = 0;
  for (std::size_t c = 0; c < col; ++c) start = s.find(delim, start) + 1;
  std::string cell = s.substr(start, s.find(delim, start) - start);
  if (decimalComma)
    for (char& ch : cell)
      if (ch == ',') ch = '.';
  return std::stod(cell);
}

}  // namespace spud::test
