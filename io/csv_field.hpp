#pragma once
// A CSV field as RFC 4180 writes it: as is, or in double quotes (a quote doubled) when it
// holds a comma, a quote or a line break. The CSV writers' one rule, so that any CSV reader
// (and read_contact_csv) reads the field back.

#include <string>

namespace stillpoint {

inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) {
    return s;
  }
  std::string q = "\"";
  for (const char c : s) {
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return q + "\"";
}

}  // namespace stillpoint
