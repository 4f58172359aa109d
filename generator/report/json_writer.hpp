// A minimal JSON writer: keys in the order written, deterministic number formatting.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace kinegen {

class JsonWriter {
 public:
  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  JsonWriter& key(const std::string& k) {
    comma();
    out_ += indent() + quote(k) + ": ";
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(const std::string& s) { return raw(quote(s)); }
  JsonWriter& value(const char* s) { return raw(quote(s)); }
  JsonWriter& value(bool b) { return raw(b ? "true" : "false"); }
  JsonWriter& value(int i) { return raw(std::to_string(i)); }
  JsonWriter& number(const std::string& formatted) { return raw(formatted); }
  JsonWriter& null() { return raw("null"); }
  std::string str() const { return out_ + "\n"; }

  static std::string quote(const std::string& s) {
    std::string q = "\"";
    for (unsigned char c : s) {
      switch (c) {
        case '"':
          q += "\\\"";
          break;
        case '\\':
          q += "\\\\";
          break;
        case '\n':
          q += "\\n";
          break;
        case '\t':
          q += "\\t";
          break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            q += buf;
          } else {
            q += static_cast<char>(c);
          }
      }
    }
    return q + "\"";
  }

 private:
  JsonWriter& raw(const std::string& v) {
    if (!after_key_) {
      comma();
      out_ += indent();
    }
    out_ += v;
    after_key_ = false;
    return *this;
  }
  JsonWriter& open(char c) {
    raw(std::string(1, c));
    first_.push_back(true);
    return *this;
  }
  JsonWriter& close(char c) {
    bool empty = first_.back();
    first_.pop_back();
    if (!empty) out_ += "\n" + indent();
    out_ += c;
    return *this;
  }
  void comma() {
    if (first_.empty()) return;
    if (!after_key_) {
      if (!first_.back()) out_ += ",";
      out_ += "\n";
      first_.back() = false;
    }
  }
  std::string indent() const { return std::string(2 * first_.size(), ' '); }

  std::string out_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

}  // namespace kinegen
