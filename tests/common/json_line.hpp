// One machine-readable result per line (the project's convention for validation.jsonl and
// benchmarks.jsonl): a flat JSON object, printed to stdout and, when the environment variable
// BPLBM_JSONL names a file, appended to it (scripts/validate.sh and scripts/bench.sh set it).
#ifndef BPLBM_JSON_LINE_HPP
#define BPLBM_JSON_LINE_HPP

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace bplbm {

class JsonLine {
 public:
  JsonLine& add(const std::string& key, const std::string& value) {
    return raw(key, "\"" + escape(value) + "\"");
  }
  JsonLine& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  JsonLine& add(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }
  JsonLine& add(const std::string& key, int value) { return raw(key, std::to_string(value)); }
  JsonLine& add(const std::string& key, long value) { return raw(key, std::to_string(value)); }
  JsonLine& add(const std::string& key, double value) {
    if (!std::isfinite(value)) return raw(key, "null");  // JSON has no NaN/Inf
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", value);
    return raw(key, buf);
  }

  // Appends every field of `other` (for extra fields such as a resolution).
  JsonLine& merge(const JsonLine& other) {
    if (other.body_.empty()) return *this;
    if (!body_.empty()) body_ += ",";
    body_ += other.body_;
    return *this;
  }

  std::string str() const { return "{" + body_ + "}"; }

  // Prints the line to stdout and appends it to $BPLBM_JSONL when set.
  void emit() const {
    const std::string line = str() + "\n";
    std::fputs(line.c_str(), stdout);
    std::fflush(stdout);
    if (const char* path = std::getenv("BPLBM_JSONL"); path && *path) {
      if (std::FILE* f = std::fopen(path, "a")) {
        std::fputs(line.c_str(), f);
        std::fclose(f);
      }
    }
  }

 private:
  JsonLine& raw(const std::string& key, const std::string& json_value) {
    if (!body_.empty()) body_ += ",";
    body_ += "\"" + escape(key) + "\":" + json_value;
    return *this;
  }
  static std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out;
  }
  std::string body_;
};

}  // namespace bplbm

#endif
