// A minimal writer for one JSON object per line (JSON Lines) or one CSV row: the same fields in
// the same order either way, so pandas reads both without a custom parser. A nested record (the
// history) is an object in JSON and its fields' columns, named "key.field", in CSV, as
// pandas.json_normalize names them.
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
  Record& add_record(const std::string& key, const Record& fields) {
    std::string json = "{";
    for (std::size_t i = 0; i < fields.fields_.size(); ++i)
      json += (i ? "," : "") + quote(fields.fields_[i].key) + ':' + fields.fields_[i].json;
    raw(key, json + "}", {});
    fields_.back().parts = fields.fields_;
    return *this;
  }

  void write_json(std::ostream& out) const {
    out << '{';
    for (std::size_t i = 0; i < fields_.size(); ++i) out << (i ? "," : "") << quote(fields_[i].key) << ':' << fields_[i].json;
    out << "}\n";
  }
  void write_csv_header(std::ostream& out) const {
    write_csv_cells(out, [](const Field& f, const std::string& prefix) { return csv_cell(prefix + f.key); });
  }
  void write_csv(std::ostream& out) const {
    write_csv_cells(out, [](const Field& f, const std::string&) { return csv_cell(f.csv); });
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
    std::vector<Field> parts;  // a nested record's fields: its CSV columns
  };
  // One cell a field, a nested record's fields in its place.
  template <class Cell>
  void write_csv_cells(std::ostream& out, Cell cell) const {
    bool first = true;
    for (const Field& f : fields_) {
      if (f.parts.empty()) {
        out << (first ? "" : ",") << cell(f, std::string());
        first = false;
      }
      for (const Field& part : f.parts) {
        out << (first ? "" : ",") << cell(part, f.key + ".");
        first = false;
      }
    }
    out << '\n';
  }
  Record& raw(const std::string& key, std::string json, std::string csv) {
    fields_.push_back({key, std::move(json), std::move(csv), {}});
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
