#pragma once
// SDK 1.3: reading a plugin deformer's annotation block (AnimalRig::deformerBlock), the
// `.shape.json` "deformer" object as JSON text, e.g. {"type": "bend", "axis": "x", "handles": 5}.
//
//   const zm::sdk::DeformerBlock block(rig.deformerBlock);   // throws std::runtime_error
//   block.rejectUnknownKeys({"axis", "handles"});            // "type" and "x-..." are always allowed
//   const std::string axis = block.string("axis", "auto");
//   const int n = block.integer("handles", 5, 3, 64);
//
// A small reader, not a general JSON library: the block must be one object whose values are
// strings, numbers, booleans, null or arrays of numbers (what a deformer's settings need).
// A plugin with richer blocks parses the text with a library of its choice. Every error is a
// std::runtime_error whose message names the key ("deformer.axis: expected a string"), so a
// deformer can let it escape bind(): the host shows it as the animal's input error.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace zm::sdk {

class DeformerBlock {
public:
    struct Value {
        enum class Kind { String, Number, Boolean, Null, Numbers } kind = Kind::Null;
        std::string text;
        double number = 0;
        bool boolean = false;
        std::vector<double> numbers;
    };

    explicit DeformerBlock(std::string_view json) : in_(json) {
        skipSpace();
        expect('{');
        skipSpace();
        if (peek() == '}') {
            ++pos_;
        } else {
            for (;;) {
                skipSpace();
                std::string key = parseString();
                skipSpace();
                expect(':');
                skipSpace();
                if (values_.count(key)) fail("deformer." + key + ": the key appears twice");
                values_[key] = parseValue(key);
                skipSpace();
                if (peek() == ',') { ++pos_; continue; }
                expect('}');
                break;
            }
        }
        skipSpace();
        if (pos_ != in_.size()) fail("deformer: text after the object");
    }

    bool has(const std::string& key) const { return values_.count(key) != 0; }
    const std::map<std::string, Value>& values() const { return values_; }

    std::string string(const std::string& key, const std::string& fallback) const {
        const Value* v = find(key, Value::Kind::String, "a string");
        return v ? v->text : fallback;
    }
    double number(const std::string& key, double fallback) const {
        const Value* v = find(key, Value::Kind::Number, "a number");
        return v ? v->number : fallback;
    }
    bool boolean(const std::string& key, bool fallback) const {
        const Value* v = find(key, Value::Kind::Boolean, "true or false");
        return v ? v->boolean : fallback;
    }
    /// An integer in [minimum, maximum].
    int integer(const std::string& key, int fallback, int minimum, int maximum) const {
        const Value* v = find(key, Value::Kind::Number, "an integer");
        if (!v) return fallback;
        if (!(v->number >= minimum && v->number <= maximum) || v->number != static_cast<double>(static_cast<int>(v->number)))
            fail("deformer." + key + ": expected an integer from " + std::to_string(minimum) + " to " + std::to_string(maximum));
        return static_cast<int>(v->number);
    }
    /// An array of numbers (empty when absent).
    std::vector<double> numbers(const std::string& key) const {
        const Value* v = find(key, Value::Kind::Numbers, "an array of numbers");
        return v ? v->numbers : std::vector<double>{};
    }
    /// Throws naming the first key that is neither "type", an "x-" extension nor in `known`.
    void rejectUnknownKeys(std::initializer_list<std::string_view> known) const {
        for (const auto& [key, value] : values_) {
            if (key == "type" || key.rfind("x-", 0) == 0) continue;
            bool ok = false;
            for (std::string_view k : known) ok = ok || key == k;
            if (!ok) fail("deformer: unknown key \"" + key + "\"");
        }
    }

private:
    [[noreturn]] static void fail(const std::string& message) { throw std::runtime_error(message); }
    const Value* find(const std::string& key, Value::Kind kind, const char* what) const {
        auto it = values_.find(key);
        if (it == values_.end()) return nullptr;
        if (it->second.kind != kind) fail("deformer." + key + ": expected " + what);
        return &it->second;
    }

    char peek() const { return pos_ < in_.size() ? in_[pos_] : '\0'; }
    void skipSpace() {
        while (pos_ < in_.size() && (in_[pos_] == ' ' || in_[pos_] == '\t' || in_[pos_] == '\n' || in_[pos_] == '\r')) ++pos_;
    }
    void expect(char c) {
        if (peek() != c) fail(std::string("deformer: expected '") + c + "' at byte " + std::to_string(pos_));
        ++pos_;
    }
    std::string parseString() {
        expect('"');
        std::string out;
        while (pos_ < in_.size() && in_[pos_] != '"') {
            char c = in_[pos_++];
            if (static_cast<unsigned char>(c) < 0x20) fail("deformer: a control character in a string");
            if (c != '\\') { out += c; continue; }
            if (pos_ >= in_.size()) break;
            c = in_[pos_++];
            switch (c) {
                case '"': case '\\': case '/': out += c; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'n': out += '\n'; break;
                case 'r': out += '\r'; break;
                case 't': out += '\t'; break;
                case 'u': out += codePoint(); break;
                default: fail("deformer: an invalid escape in a string");
            }
        }
        expect('"');
        return out;
    }
    /// \uXXXX as UTF-8 (surrogate pairs are not combined: settings are plain text).
    std::string codePoint() {
        if (pos_ + 4 > in_.size()) fail("deformer: a truncated \\u escape");
        unsigned cp = 0;
        const auto r = std::from_chars(in_.data() + pos_, in_.data() + pos_ + 4, cp, 16);
        if (r.ptr != in_.data() + pos_ + 4) fail("deformer: an invalid \\u escape");
        pos_ += 4;
        std::string s;
        if (cp < 0x80) s += static_cast<char>(cp);
        else if (cp < 0x800) s += {static_cast<char>(0xC0 | (cp >> 6)), static_cast<char>(0x80 | (cp & 0x3F))};
        else s += {static_cast<char>(0xE0 | (cp >> 12)), static_cast<char>(0x80 | ((cp >> 6) & 0x3F)), static_cast<char>(0x80 | (cp & 0x3F))};
        return s;
    }
    double parseNumber(const std::string& key) {
        double x = 0;
        const auto r = std::from_chars(in_.data() + pos_, in_.data() + in_.size(), x);
        // from_chars also reads "inf" and "nan", which JSON has not: a value must be finite.
        if (r.ec != std::errc() || r.ptr == in_.data() + pos_ || !std::isfinite(x))
            fail("deformer." + key + ": expected a value");
        pos_ = static_cast<std::size_t>(r.ptr - in_.data());
        return x;
    }
    bool word(std::string_view w) {
        if (in_.substr(pos_, w.size()) != w) return false;
        pos_ += w.size();
        return true;
    }
    Value parseValue(const std::string& key) {
        Value v;
        const char c = peek();
        if (c == '"') {
            v.kind = Value::Kind::String;
            v.text = parseString();
        } else if (c == '[') {
            ++pos_;
            v.kind = Value::Kind::Numbers;
            skipSpace();
            if (peek() == ']') { ++pos_; return v; }
            for (;;) {
                skipSpace();
                if (peek() != '-' && (peek() < '0' || peek() > '9')) fail("deformer." + key + ": expected an array of numbers");
                v.numbers.push_back(parseNumber(key));
                skipSpace();
                if (peek() == ',') { ++pos_; continue; }
                expect(']');
                break;
            }
        } else if (c == '{') {
            fail("deformer." + key + ": nested objects are not supported by DeformerBlock");
        } else if (word("true")) {
            v.kind = Value::Kind::Boolean;
            v.boolean = true;
        } else if (word("false")) {
            v.kind = Value::Kind::Boolean;
        } else if (word("null")) {
            v.kind = Value::Kind::Null;
        } else {
            v.kind = Value::Kind::Number;
            v.number = parseNumber(key);
        }
        return v;
    }

    std::string_view in_;
    std::size_t pos_ = 0;
    std::map<std::string, Value> values_;
};

}  // namespace zm::sdk
