#pragma once
// A small JSON writer for the CLI's --json output: objects, arrays, strings, numbers,
// booleans, written in order with the commas placed for the caller.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace brep::cli {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double x);
  JsonWriter& value(long x);
  JsonWriter& value(int x) { return value(static_cast<long>(x)); }
  JsonWriter& value(std::size_t x) { return value(static_cast<long>(x)); }
  JsonWriter& value(bool b);

 private:
  void separate();
  void write_string(std::string_view s);
  std::ostream& out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

}  // namespace brep::cli
