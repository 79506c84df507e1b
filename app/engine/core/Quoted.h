#pragma once
// Quoting user data (a JSON key, a name from a file) inside an error message. Messages are
// one line ("FILE: problem", core/Error.h), so control characters are escaped.
#include <cstdio>
#include <string>

namespace zm {

/// `text` in double quotes with \n, \r, \t, " and \ escaped and other control bytes as \xNN.
inline std::string quote(const std::string& text) {
    std::string out = "\"";
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (c == '"' || c == '\\') (out += '\\') += ch;
        else if (c < 0x20 || c == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        } else out += ch;
    }
    return out + "\"";
}

}  // namespace zm
