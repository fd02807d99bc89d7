// A small streaming JSON writer for --stats and the benchmark: objects,
// arrays, strings (escaped), numbers (non-finite written as null, which JSON
// has no other way to say).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace tribbles {

class JsonWriter {
public:
    JsonWriter& begin_object(std::string_view key = {});
    JsonWriter& end_object();
    JsonWriter& begin_array(std::string_view key = {});
    JsonWriter& end_array();
    JsonWriter& value(std::string_view key, double v);
    JsonWriter& value(std::string_view key, long long v);
    JsonWriter& value(std::string_view key, int v) { return value(key, (long long)v); }
    JsonWriter& value(std::string_view key, unsigned long long v);
    JsonWriter& value(std::string_view key, std::string_view v);
    JsonWriter& value(std::string_view key, const char* v) { return value(key, std::string_view(v)); }
    JsonWriter& value(std::string_view key, bool v);
    JsonWriter& null(std::string_view key);
    // Array elements: the same calls with an empty key.

    const std::string& str() const { return out_; }

private:
    void key(std::string_view k);
    void raw(std::string_view k, std::string_view text);
    std::string out_;
    std::vector<bool> first_; // per open container: no element written yet
};

std::string json_escape(std::string_view s);

} // namespace tribbles
