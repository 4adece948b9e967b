#include "grainbridge/io/RunSummary.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::io {

namespace {
std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}
}  // namespace

std::string RunSummary::quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

void RunSummary::set(const std::string& key, const std::string& value) {
  entries_.emplace_back(key, quote(value));
}
void RunSummary::set(const std::string& key, double value) { entries_.emplace_back(key, number(value)); }
void RunSummary::set(const std::string& key, long long value) {
  entries_.emplace_back(key, std::to_string(value));
}
void RunSummary::set(const std::string& key, bool value) {
  entries_.emplace_back(key, value ? "true" : "false");
}
void RunSummary::set(const std::string& key, const std::vector<double>& values) {
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + number(values[i]);
  entries_.emplace_back(key, s + "]");
}

void RunSummary::write(const std::string& path) const {
  std::ofstream os(path);
  if (!os) throw RunError("cannot write " + path);
  os << "{\n";
  for (size_t i = 0; i < entries_.size(); ++i)
    os << "  " << quote(entries_[i].first) << ": " << entries_[i].second
       << (i + 1 < entries_.size() ? ",\n" : "\n");
  os << "}\n";
  os.close();
  if (!os) throw RunError("cannot write " + path);
}

}  // namespace grainbridge::io
