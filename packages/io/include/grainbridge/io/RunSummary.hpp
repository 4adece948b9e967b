#pragma once
/// \file RunSummary.hpp
/// \brief summary.json: what ran, how big it was, how it ended.

#include <string>
#include <vector>

namespace grainbridge::io {

/// \brief An ordered set of key/value pairs written as one flat JSON object.
class RunSummary {
 public:
  void set(const std::string& key, const std::string& value);
  void set(const std::string& key, const char* value) { set(key, std::string(value)); }
  void set(const std::string& key, double value);
  void set(const std::string& key, long long value);
  void set(const std::string& key, bool value);
  void set(const std::string& key, const std::vector<double>& values);
  /// Writes the object to \p path (replaces the file); RunError naming \p path if it cannot.
  void write(const std::string& path) const;
  /// JSON string literal of \p s, escaped.
  static std::string quote(const std::string& s);

 private:
  std::vector<std::pair<std::string, std::string>> entries_;  // key, JSON text
};

}  // namespace grainbridge::io
