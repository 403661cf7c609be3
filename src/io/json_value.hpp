// A JSON document in memory and its strict parser: the one reader of JSON text in the lab
// (scenario files, links, the "lab" settings, the language tables). Objects keep their keys
// in the order read. It throws nothing: the web build has no exceptions (issue 12: size), and
// bad text is an ordinary input with a message ("line 1, column 23: expected a value, got ','").
// Written back (dump) it is nlohmann's dump() text, through json::Writer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace fivebar::json {

class Value {
 public:
  enum class Type : unsigned char { Null, Bool, Int, UInt, Float, String, Array, Object };
  struct Member;

  // Object members, in order: it.key(), it.value(), as nlohmann's iterators.
  class const_iterator {
   public:
    explicit const_iterator(const Member* m) : m_(m) {}
    const std::string& key() const;
    const Value& value() const;
    const Member& operator*() const { return *m_; }
    const Member* operator->() const { return m_; }
    const_iterator& operator++();
    bool operator==(const const_iterator& o) const { return m_ == o.m_; }
    bool operator!=(const const_iterator& o) const { return m_ != o.m_; }

   private:
    const Member* m_;
  };

  Value() = default;

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::Null; }
  bool is_boolean() const { return type_ == Type::Bool; }
  bool is_number() const { return type_ == Type::Int || type_ == Type::UInt || type_ == Type::Float; }
  bool is_number_integer() const { return type_ == Type::Int || type_ == Type::UInt; }
  bool is_string() const { return type_ == Type::String; }
  bool is_array() const { return type_ == Type::Array; }
  bool is_object() const { return type_ == Type::Object; }

  // Elements of an array or members of an object; 0 for any other value.
  std::size_t size() const;
  bool empty() const { return size() == 0; }
  // The i-th element of an array (a null value past its end or for any other value).
  const Value& operator[](std::size_t i) const;
  const Value& operator[](int i) const { return (*this)[static_cast<std::size_t>(i)]; }  // c[0]: not a key
  // The member `key` of an object (a null value when it has none).
  const Value& operator[](std::string_view key) const;
  const Value& operator[](const char* key) const { return (*this)[std::string_view(key)]; }
  const Value& operator[](const std::string& key) const { return (*this)[std::string_view(key)]; }
  bool contains(std::string_view key) const { return find(key) != end(); }
  const_iterator find(std::string_view key) const;
  const_iterator begin() const;  // an object's members (none for any other value)
  const_iterator end() const;

  // The value as T: a number as any arithmetic type, a bool, a string (a default T when the
  // value is of another kind; callers check is_…() first).
  template <class T>
  T get() const {
    if constexpr (std::is_same_v<T, bool>) {
      return boolean_;
    } else if constexpr (std::is_arithmetic_v<T>) {
      return type_ == Type::Int ? static_cast<T>(int_) : type_ == Type::UInt ? static_cast<T>(uint_) : static_cast<T>(float_);
    } else {
      static_assert(std::is_same_v<T, std::string>, "get<T>: a number, bool or std::string");
      return string_;
    }
  }

  // nlohmann's dump(): compact for indent < 0, else one element per line.
  std::string dump(int indent = -1) const;

 private:
  friend class Parser;
  Type type_ = Type::Null;
  bool boolean_ = false;
  std::int64_t int_ = 0;    // Type::Int (negative integers)
  std::uint64_t uint_ = 0;  // Type::UInt (integers ≥ 0)
  double float_ = 0.0;      // Type::Float
  std::string string_;
  std::vector<Value> array_;
  std::vector<Member> object_;
};

struct Value::Member {
  std::string key;
  Value value;
};

inline const std::string& Value::const_iterator::key() const { return m_->key; }
inline const Value& Value::const_iterator::value() const { return m_->value; }
inline Value::const_iterator& Value::const_iterator::operator++() {
  ++m_;
  return *this;
}

// Why a parse failed: the text is not JSON, it nests too deep, or an object repeats a key.
enum class ParseError { None, Syntax, TooDeep, DuplicateKey };

struct ParseResult {
  ParseError error = ParseError::None;
  // Syntax: "line L, column C: why"; TooDeep: "nesting deeper than N levels"; DuplicateKey: the key.
  std::string message;
  bool ok() const { return error == ParseError::None; }
};

// RFC 8259 text (a UTF-8 byte order mark before it is skipped): any value at the top, numbers
// finite doubles (integers within 64 bits kept exact), strings valid UTF-8, no two equal keys
// in an object, arrays and objects at most maxDepth inside each other. `out` is left as it was
// on failure.
ParseResult parse(std::string_view text, int maxDepth, Value& out);

class Writer;
// v as the next value of w.
void write(Writer& w, const Value& v);

}  // namespace fivebar::json
