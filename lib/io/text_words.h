// Whitespace helpers shared by the scene reader and the tools that rewrite scene lines (fillerpack sweep).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace fpk {

// s without leading and trailing blanks, tabs and carriage returns.
inline std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The whitespace-separated words of text.
inline std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  std::string s;
  while (in >> s) w.push_back(s);
  return w;
}

}  // namespace fpk
