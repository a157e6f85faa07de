// A minimal writer for one flat JSON object per line (JSON Lines) or one CSV row: the same
// fields in the same order either way, so pandas reads both without a custom parser.
#pragma once

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace acoga::bench {

class Record {
 public:
  Record& add(const std::string& key, const std::string& value) { return raw(key, quote(value), value); }
  Record& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  Record& add(const std::string& key, std::string_view value) { return add(key, std::string(value)); }
  Record& add(const std::string& key, double value) { return raw(key, number(value), number_csv(value)); }
  Record& add(const std::string& key, long long value) { return raw(key, std::to_string(value), std::to_string(value)); }
  Record& add(const std::string& key, int value) { return add(key, static_cast<long long>(value)); }
  Record& add(const std::string& key, unsigned long long value) {
    return raw(key, std::to_string(value), std::to_string(value));
  }
  Record& add(const std::string& key, unsigned long value) { return add(key, static_cast<unsigned long long>(value)); }
  Record& add(const std::string& key, bool value) { return raw(key, value ? "true" : "false", value ? "true" : "false"); }
  Record& null(const std::string& key) { return raw(key, "null", ""); }
  template <class T>
  Record& add_array(const std::string& key, const std::vector<T>& values) {
    std::string json = "[", csv;
    for (std::size_t i = 0; i < values.size(); ++i) {
      json += (i ? "," : "") + number(double(values[i]));
      csv += (i ? " " : "") + number_csv(double(values[i]));
    }
    return raw(key, json + "]", csv);
  }

  void write_json(std::ostream& out) const {
    out << '{';
    for (std::size_t i = 0; i < fields_.size(); ++i) out << (i ? "," : "") << quote(fields_[i].key) << ':' << fields_[i].json;
    out << "}\n";
  }
  void write_csv_header(std::ostream& out) const {
    for (std::size_t i = 0; i < fields_.size(); ++i) out << (i ? "," : "") << fields_[i].key;
    out << '\n';
  }
  void write_csv(std::ostream& out) const {
    for (std::size_t i = 0; i < fields_.size(); ++i) out << (i ? "," : "") << csv_cell(fields_[i].csv);
    out << '\n';
  }

  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
      if (ch == '"' || ch == '\\') {
        out += '\\';
        out += ch;
      } else if (static_cast<unsigned char>(ch) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", ch);
        out += buf;
      } else {
        out += ch;
      }
    }
    return out + "\"";
  }

 private:
  struct Field {
    std::string key, json, csv;
  };
  Record& raw(const std::string& key, std::string json, std::string csv) {
    fields_.push_back({key, std::move(json), std::move(csv)});
    return *this;
  }
  // JSON has no infinity or NaN: they are written as null (CSV: empty).
  static std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);  // round-trips exactly
    return buf;
  }
  static std::string number_csv(double v) { return std::isfinite(v) ? number(v) : ""; }
  static std::string csv_cell(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return out + "\"";
  }
  std::vector<Field> fields_;
};

}  // namespace acoga::bench
