// The JSON document and its strict parser (json_value.hpp): a recursive descent over the
// bytes, depth-bounded, that stops at the first error and says where it is.
#include "io/json_value.hpp"

#include "io/json_writer.hpp"
#include "io/utf8.hpp"

#include <cmath>
#include <cstdlib>
#include <unordered_set>

namespace fivebar::json {

namespace {

const Value& nullValue() {
  static const Value v;
  return v;
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

// ---- the document ----

std::size_t Value::size() const {
  return type_ == Type::Array ? array_.size() : type_ == Type::Object ? object_.size() : 0;
}

const Value& Value::operator[](std::size_t i) const {
  return type_ == Type::Array && i < array_.size() ? array_[i] : nullValue();
}

const Value& Value::operator[](std::string_view key) const {
  const const_iterator it = find(key);
  return it == end() ? nullValue() : it.value();
}

Value::const_iterator Value::find(std::string_view key) const {
  for (const_iterator it = begin(); it != end(); ++it)
    if (it.key() == key) return it;
  return end();
}

Value::const_iterator Value::begin() const { return const_iterator(object_.data()); }
Value::const_iterator Value::end() const { return const_iterator(object_.data() + object_.size()); }

void write(Writer& w, const Value& v) {
  switch (v.type()) {
    case Value::Type::Null: w.null(); break;
    case Value::Type::Bool: w.value(v.get<bool>()); break;
    case Value::Type::Int: w.value(v.get<long long>()); break;
    case Value::Type::UInt: w.value(v.get<unsigned long long>()); break;
    case Value::Type::Float: w.value(v.get<double>()); break;
    case Value::Type::String: w.value(v.get<std::string>()); break;
    case Value::Type::Array:
      w.beginArray();
      for (std::size_t i = 0; i < v.size(); ++i) write(w, v[i]);
      w.endArray();
      break;
    case Value::Type::Object:
      w.beginObject();
      for (auto it = v.begin(); it != v.end(); ++it) {
        w.key(it.key());
        write(w, it.value());
      }
      w.endObject();
      break;
  }
}

std::string Value::dump(int indent) const {
  Writer w(indent);
  write(w, *this);
  return w.take();
}

// ---- the parser ----

class Parser {
 public:
  Parser(std::string_view text, int maxDepth)
      : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), maxDepth_(maxDepth) {}

  ParseResult run(Value& out) {
    const auto byte = [this](int i) { return static_cast<unsigned char>(p_[i]); };
    if (end_ - p_ >= 3 && byte(0) == 0xEF && byte(1) == 0xBB && byte(2) == 0xBF) p_ += 3;  // a byte order mark
    Value v;
    skipSpace();
    if (value(v, 0)) {
      skipSpace();
      if (p_ != end_) expected("the end of the text after the value");
    }
    if (result_.ok()) out = std::move(v);
    return result_;
  }

 private:
  bool syntax(const char* at, const std::string& why) {
    if (!result_.ok()) return false;
    int line = 1, column = 1;
    for (const char* c = begin_; c < at; ++c) {
      if (*c == '\n') { ++line; column = 1; }
      else ++column;
    }
    result_.error = ParseError::Syntax;
    result_.message = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + why;
    return false;
  }
  // "expected X, got Y" at the current byte.
  bool expected(const char* what) {
    std::string got;
    if (p_ == end_) {
      got = "the end of the text";
    } else {
      const unsigned char c = static_cast<unsigned char>(*p_);
      if (c >= 0x20 && c < 0x7F) {
        got = std::string("'") + *p_ + "'";
      } else {
        static const char hex[] = "0123456789ABCDEF";
        got = std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
      }
    }
    return syntax(p_, std::string("expected ") + what + ", got " + got);
  }

  void skipSpace() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
  }

  bool value(Value& v, int depth) {
    if (p_ == end_) return expected("a value");
    switch (*p_) {
      case '{': return object(v, depth + 1);
      case '[': return array(v, depth + 1);
      case '"':
        v.type_ = Value::Type::String;
        return string(v.string_);
      case 't': return literal("true", v, Value::Type::Bool, true);
      case 'f': return literal("false", v, Value::Type::Bool, false);
      case 'n': return literal("null", v, Value::Type::Null, false);
      default:
        if (*p_ == '-' || isDigit(*p_)) return number(v);
        return expected("a value");
    }
  }

  bool literal(const char* word, Value& v, Value::Type type, bool b) {
    const std::string_view w(word);
    if (static_cast<std::size_t>(end_ - p_) < w.size() || std::string_view(p_, w.size()) != w)
      return syntax(p_, std::string("invalid literal (expected ") + word + ")");
    p_ += w.size();
    v.type_ = type;
    v.boolean_ = b;
    return true;
  }

  bool deeper(int depth) {
    if (depth <= maxDepth_) return true;
    if (result_.ok()) {
      result_.error = ParseError::TooDeep;
      result_.message = "nesting deeper than " + std::to_string(maxDepth_) + " levels";
    }
    return false;
  }

  bool object(Value& v, int depth) {
    if (!deeper(depth)) return false;
    ++p_;  // '{'
    v.type_ = Value::Type::Object;
    std::unordered_set<std::string> keys;  // only for a large object: a small one is scanned
    skipSpace();
    if (p_ != end_ && *p_ == '}') { ++p_; return true; }
    for (;;) {
      if (p_ == end_ || *p_ != '"') return expected("'\"' to start a key");
      std::string key;
      if (!string(key)) return false;
      if (isDuplicate(v.object_, keys, key)) {
        result_.error = ParseError::DuplicateKey;
        result_.message = key;
        return false;
      }
      skipSpace();
      if (p_ == end_ || *p_ != ':') return expected("':' after a key");
      ++p_;
      skipSpace();
      v.object_.push_back({std::move(key), Value()});
      if (!value(v.object_.back().value, depth)) return false;
      skipSpace();
      if (p_ != end_ && *p_ == ',') { ++p_; skipSpace(); continue; }
      if (p_ != end_ && *p_ == '}') { ++p_; return true; }
      return expected("',' or '}' in an object");
    }
  }

  static bool isDuplicate(const std::vector<Value::Member>& members, std::unordered_set<std::string>& keys,
                          const std::string& key) {
    constexpr std::size_t kScanned = 16;
    if (members.size() < kScanned) {
      for (const Value::Member& m : members)
        if (m.key == key) return true;
      return false;
    }
    if (keys.empty())
      for (const Value::Member& m : members) keys.insert(m.key);
    return !keys.insert(key).second;
  }

  bool array(Value& v, int depth) {
    if (!deeper(depth)) return false;
    ++p_;  // '['
    v.type_ = Value::Type::Array;
    skipSpace();
    if (p_ != end_ && *p_ == ']') { ++p_; return true; }
    for (;;) {
      v.array_.emplace_back();
      if (!value(v.array_.back(), depth)) return false;
      skipSpace();
      if (p_ != end_ && *p_ == ',') { ++p_; skipSpace(); continue; }
      if (p_ != end_ && *p_ == ']') { ++p_; return true; }
      return expected("',' or ']' in an array");
    }
  }

  bool number(Value& v) {
    const char* start = p_;
    const bool negative = *p_ == '-';
    if (negative) ++p_;
    if (p_ == end_ || !isDigit(*p_)) return expected("a digit in the number");
    if (*p_ == '0') ++p_;
    else while (p_ != end_ && isDigit(*p_)) ++p_;
    bool integer = true;
    if (p_ != end_ && *p_ == '.') {
      integer = false;
      ++p_;
      if (p_ == end_ || !isDigit(*p_)) return expected("a digit after the decimal point");
      while (p_ != end_ && isDigit(*p_)) ++p_;
    }
    if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
      integer = false;
      ++p_;
      if (p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ == end_ || !isDigit(*p_)) return expected("a digit in the exponent");
      while (p_ != end_ && isDigit(*p_)) ++p_;
    }
    const std::string token(start, p_);
    if (integer && exactInteger(token, negative, v)) return true;
    // Not an integer, or one beyond 64 bits: the nearest double, as nlohmann reads it.
    const double d = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(d)) return syntax(start, "number overflow parsing '" + token + "'");
    v.type_ = Value::Type::Float;
    v.float_ = d;
    return true;
  }

  static bool exactInteger(const std::string& token, bool negative, Value& v) {
    std::uint64_t u = 0;
    for (std::size_t i = negative ? 1 : 0; i < token.size(); ++i) {
      const auto d = static_cast<std::uint64_t>(token[i] - '0');
      if (u > (UINT64_MAX - d) / 10) return false;
      u = u * 10 + d;
    }
    if (!negative) {
      v.type_ = Value::Type::UInt;
      v.uint_ = u;
      return true;
    }
    constexpr std::uint64_t kMostNegative = static_cast<std::uint64_t>(INT64_MAX) + 1;
    if (u > kMostNegative) return false;
    v.type_ = Value::Type::Int;
    v.int_ = u == kMostNegative ? INT64_MIN : -static_cast<std::int64_t>(u);
    return true;
  }

  bool string(std::string& out) {
    const char* open = p_;
    ++p_;  // '"'
    for (;;) {
      if (p_ == end_) return syntax(open, "a string without its closing '\"'");
      const unsigned char c = static_cast<unsigned char>(*p_);
      if (c == '"') { ++p_; return true; }
      if (c < 0x20) return syntax(p_, "a control character in a string (write it as an escape, e.g. \\n)");
      if (c == '\\') {
        if (!escape(out)) return false;
        continue;
      }
      const utf8::Sequence q = utf8::scan(reinterpret_cast<const unsigned char*>(p_), reinterpret_cast<const unsigned char*>(end_));
      if (!q.wellFormed) return syntax(p_, "invalid UTF-8 in a string");
      const std::size_t n = q.length;
      out.append(p_, n);
      p_ += static_cast<std::ptrdiff_t>(n);
    }
  }

  bool escape(std::string& out) {
    const char* at = p_;
    ++p_;  // '\\'
    if (p_ == end_) return syntax(at, "a string without its closing '\"'");
    const char e = *p_++;
    switch (e) {
      case '"': out += '"'; return true;
      case '\\': out += '\\'; return true;
      case '/': out += '/'; return true;
      case 'b': out += '\b'; return true;
      case 'f': out += '\f'; return true;
      case 'n': out += '\n'; return true;
      case 'r': out += '\r'; return true;
      case 't': out += '\t'; return true;
      case 'u': break;
      default: return syntax(at, "invalid escape in a string");
    }
    std::uint32_t cp = 0;
    if (!hex4(at, cp)) return false;
    if (cp >= 0xDC00 && cp <= 0xDFFF) return syntax(at, "a \\u escape of a lone low surrogate");
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      std::uint32_t low = 0;
      if (end_ - p_ < 2 || p_[0] != '\\' || p_[1] != 'u') return syntax(at, "a high surrogate without its low surrogate");
      p_ += 2;
      if (!hex4(at, low)) return false;
      if (low < 0xDC00 || low > 0xDFFF) return syntax(at, "a high surrogate without its low surrogate");
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    }
    utf8::append(out, cp);
    return true;
  }

  bool hex4(const char* at, std::uint32_t& cp) {
    if (end_ - p_ < 4) return syntax(at, "a \\u escape needs 4 hexadecimal digits");
    for (int i = 0; i < 4; ++i) {
      const int h = hexDigit(p_[i]);
      if (h < 0) return syntax(at, "a \\u escape needs 4 hexadecimal digits");
      cp = cp * 16 + static_cast<std::uint32_t>(h);
    }
    p_ += 4;
    return true;
  }

  const char* begin_;
  const char* p_;
  const char* end_;
  int maxDepth_;
  ParseResult result_;
};

ParseResult parse(std::string_view text, int maxDepth, Value& out) { return Parser(text, maxDepth).run(out); }

}  // namespace fivebar::json
