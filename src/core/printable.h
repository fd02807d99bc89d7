// User text quoted in a message, made safe for one line on a terminal:
// control bytes and bytes above 0x7e become \xNN, and very long text is cut.
#pragma once
#include <string>
#include <string_view>

namespace tribbles {

inline std::string printable(std::string_view text, std::size_t max_length = 200) {
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (unsigned char c : text.substr(0, max_length)) {
        if (c >= 0x20 && c < 0x7f) {
            out += char(c);
        } else {
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    if (text.size() > max_length) out += "...";
    return out;
}

} // namespace tribbles
